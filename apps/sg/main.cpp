// sg: the scene-graph engine's command-line tool. `sg help` lists the subcommands.
#include <array>
#include <cstdio>
#include <string_view>
#include <vector>

#include "commands.hpp"

namespace {

struct Command {
    std::string_view name;
    std::string_view summary;
    int (*run)(sg::tool::Arguments);
};

constexpr std::array kCommands = {
    Command{"rotation", "convert rotations between representations (JSON Lines on stdin)",
            sg::tool::runRotation},
    Command{"diff", "compare two PNG images (exit 0 when they match)", sg::tool::runDiff},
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

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    if (args.empty())
        return printUsage(stderr);
    if (args[0] == "help" || args[0] == "--help" || args[0] == "-h")
        return printUsage(stdout);
    for (const Command& c : kCommands) {
        if (c.name == args[0])
            return c.run(sg::tool::Arguments(args).subspan(1));
    }
    std::fprintf(stderr, "sg: unknown command '%.*s'\n\n", int(args[0].size()), args[0].data());
    return printUsage(stderr);
}
