#include "load_viewer_scene.hpp"

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/io/scene_loader.hpp"

namespace sg::viewer {

LoadedScene loadViewerScene(const std::filesystem::path& path) {
    static const BehaviourRegistry registry = BehaviourRegistry::withBuiltins();
    std::vector<std::string> warnings;
    SceneLoadOptions options;
    options.warnings = &warnings;
    Scene scene = loadScene(path, registry, options);
    return {std::move(scene), std::move(warnings)};
}

}  // namespace sg::viewer
