#include "tool_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace sg::tool {

void reportError(std::string_view command, std::string_view message) {
    const std::string shown = printable(message);
    std::fprintf(stderr, "sg %.*s: %s\n", int(command.size()), command.data(), shown.c_str());
}

bool flushStandardOutput(std::string_view command) {
    static bool reported = false;  // stdout is one stream per process: say it once
    errno = 0;
    if (std::fflush(stdout) == 0 && std::ferror(stdout) == 0)
        return true;
    const int error = errno;
    if (!reported) {
        reported = true;
        reportError(command, std::string("cannot write standard output (") +
                                 (error != 0 ? std::strerror(error) : "write error") + ")");
    }
    return false;
}

}  // namespace sg::tool
