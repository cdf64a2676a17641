#include "tool_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace sg::tool {

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte != 0x7f) {
            out += c;
            continue;
        }
        constexpr char kHex[] = "0123456789abcdef";
        out += "\\x";
        out += kHex[byte >> 4];
        out += kHex[byte & 0xf];
    }
    return out;
}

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
