#include "command_scene.hpp"

#include <cstdio>
#include <vector>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/io/scene_loader.hpp"

namespace sg::tool {

Scene loadCommandScene(std::string_view command, const std::string& path,
                       std::string_view gltfScene) {
    std::vector<std::string> warnings;
    SceneLoadOptions load;
    load.scene = parseGltfSceneChoice(gltfScene);
    load.warnings = &warnings;
    Scene scene = loadScene(path, BehaviourRegistry::withBuiltins(), load);
    for (const std::string& warning : warnings) {
        std::fprintf(stderr, "sg %.*s: warning: %s\n", int(command.size()), command.data(),
                     warning.c_str());
    }
    return scene;
}

std::optional<InputScript> loadInputScript(const std::optional<std::string>& path) {
    if (!path)
        return std::nullopt;
    return InputScript::load(*path);
}

}  // namespace sg::tool
