// sg validate: loads a scene file or glTF model the way every other command does and says whether
// it loads, with its warnings, so that a user can check a file before rendering it.
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "sg/core/error.hpp"
#include "sg/io/scene_loader.hpp"

namespace sg::tool {
namespace {

constexpr int kLoads = 0;
constexpr int kFails = 1;
constexpr int kUsage = 2;

constexpr std::string_view kHelp =
    R"(usage: sg validate FILE [--scene S]

Loads FILE (a .gltf or .glb glTF 2.0 model, or a .json scene file) with every check the other
commands make, and prints what it found to stdout, one line each, as
`<file>: <JSON pointer>: <what>`:

  warning: ...   something ignored or approximated (an unsupported optional extension, a
                 matrix that is no translation-rotation-scale); the file still loads
  error: ...     why the file does not load (loading stops at the first error); the
                 warnings found before it are printed too (a scene file's models
                 that loaded; a glTF import that fails keeps none of its own)

followed by `ok` when the file loads.

  --scene S     glTF only: also check that scene S (an index or a name) can be chosen

Exit status: 0 the file loads (warnings allowed), 1 it does not, 2 usage error.

Example:
  sg validate model.glb
)";

struct Options {
    std::string file;
    std::string scene;
};

Options parseArguments(Arguments args) {
    Options options;
    bool haveFile = false;
    ArgumentReader in(args);
    while (in.next()) {
        if (in.is("--scene")) {
            options.scene = std::string(in.value());
            if (options.scene.empty())
                throw Error(ErrorCode::InvalidArgument, "--scene needs a scene index or name");
        } else if (in.isOption()) {
            in.rejectOption();
        } else if (!haveFile) {
            options.file = std::string(in.name());
            haveFile = true;
        } else {
            throw Error(ErrorCode::InvalidArgument,
                        "too many arguments ('" + std::string(in.name()) + "'): give one file");
        }
    }
    if (!haveFile)
        throw Error(ErrorCode::InvalidArgument, "give a file to validate");
    return options;
}

}  // namespace

int runValidate(Arguments args) {
    if (printHelpIfAsked(args, kHelp))
        return kLoads;
    const std::optional<Options> parsed = parseOrReport("validate", args, parseArguments);
    if (!parsed)
        return kUsage;
    std::vector<std::string> warnings;
    SceneLoadOptions load;
    load.scene = parseGltfSceneChoice(parsed->scene);
    load.warnings = &warnings;
    int status = kLoads;
    std::string error;
    try {
        loadScene(parsed->file, BehaviourRegistry::withBuiltins(), load);
    } catch (const Error& e) {
        error = e.what();
        status = kFails;
    } catch (const std::exception& e) {  // std::bad_alloc and the like: still an answer
        error = std::string("validate: ") + e.what();
        status = kFails;
    }
    for (const std::string& warning : warnings)
        std::printf("warning: %s\n", warning.c_str());
    if (status == kLoads)
        std::printf("ok\n");
    else
        std::printf("error: %s\n", error.c_str());
    return status;
}

}  // namespace sg::tool
