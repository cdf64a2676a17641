// Test support: run a shell command and collect its exit status and standard output, for the
// tests that drive the built `sg` tool as a user would.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <memory>
#include <string>

namespace sg::test {

struct CommandOutcome {
    int status = -1;  // the exit status, -1 when it did not exit normally (or could not start)
    std::string out;
};

inline CommandOutcome runCommand(const std::string& command) {
    CommandOutcome run;
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    if (!pipe)
        return run;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0)
        run.out.append(buffer, n);
    const int raw = pclose(pipe.release());
    run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    return run;
}

}  // namespace sg::test
