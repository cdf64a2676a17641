// sg: the scene-graph engine's command-line tool. `sg help` lists the subcommands.
#include <array>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "commands.hpp"
#include "tool_output.hpp"

namespace {

struct Command {
    std::string_view name;
    std::string_view summary;
    int (*run)(sg::tool::Arguments);
    int failed = 1;  // the exit status for running out of memory or failing to write stdout
};

constexpr std::array kCommands = {
    Command{"rotation", "convert rotations between representations (JSON Lines on stdin)",
            sg::tool::runRotation},
    Command{"diff", "compare two PNG images (exit 0 when they match)", sg::tool::runDiff,
            2},  // 1 means "the images differ"
    Command{"dump", "print a scene's nodes at a simulated time, as JSON", sg::tool::runDump},
    Command{"render", "render a scene at a simulated time (or a frame sequence) to PNG",
            sg::tool::runRender},
    Command{"export", "write a scene as glTF 2.0 (.glb or .gltf), behaviours baked to animation",
            sg::tool::runExport},
    Command{"validate", "check that a glTF model or scene file loads; errors and warnings",
            sg::tool::runValidate},
};

int printUsage(std::FILE* out) {
    std::fprintf(out, "usage: sg <command> [arguments]\n\ncommands:\n");
    for (const Command& c : kCommands) {
        std::fprintf(out, "  %-10.*s %.*s\n", int(c.name.size()), c.name.data(),
                     int(c.summary.size()), c.summary.data());
    }
    std::fprintf(out, "\n`sg <command> --help` describes one command.\n");
    return out == stdout ? 0 : 2;
}

// Runs the command; what it printed must reach stdout, and no exception may leave main.
int run(const Command& c, sg::tool::Arguments args) {
    int status = c.failed;
    try {
        status = c.run(args);
    } catch (const std::bad_alloc&) {
        sg::tool::reportError(c.name, "out of memory");
    } catch (const std::exception& e) {
        sg::tool::reportError(c.name, std::string("unexpected error: ") + e.what());
    }
    return sg::tool::flushStandardOutput(c.name) ? status : c.failed;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    if (args.empty())
        return printUsage(stderr);
    if (args[0] == "help" || args[0] == "--help" || args[0] == "-h") {
        printUsage(stdout);
        return sg::tool::flushStandardOutput("help") ? 0 : 1;
    }
    for (const Command& c : kCommands) {
        if (c.name == args[0])
            return run(c, sg::tool::Arguments(args).subspan(1));
    }
    const std::string shown = sg::tool::printable(args[0]);
    std::fprintf(stderr, "sg: unknown command '%s'\n\n", shown.c_str());
    return printUsage(stderr);
}
