#include "command_scene.hpp"

#include <filesystem>
#include <system_error>
#include <vector>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/core/error.hpp"
#include "sg/io/regular_file.hpp"
#include "sg/io/scene_loader.hpp"
#include "tool_output.hpp"

namespace sg::tool {

Scene loadCommandScene(std::string_view command, const std::string& path,
                       std::string_view gltfScene, std::vector<std::filesystem::path>* files) {
    std::vector<std::string> warnings;
    SceneLoadOptions load;
    load.scene = parseGltfSceneChoice(gltfScene);
    load.warnings = &warnings;
    load.files = files;
    requireRegularFile(path, "");
    Scene scene = loadScene(path, BehaviourRegistry::withBuiltins(), load);
    for (const std::string& warning : warnings) {
        reportError(command, "warning: " + warning);
    }
    return scene;
}

std::optional<InputScript> loadInputScript(const std::optional<std::string>& path) {
    if (!path)
        return std::nullopt;
    // InputScript::load() reads a folder as an empty script: refuse it here.
    std::error_code ec;
    if (std::filesystem::is_directory(*path, ec)) {
        throw Error(ErrorCode::IoError,
                    "--input '" + *path + "' is a directory, not a key script file");
    }
    requireRegularFile(*path, "--input");
    return InputScript::load(*path);
}

}  // namespace sg::tool
