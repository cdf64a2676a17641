#include "load_viewer_scene.hpp"

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/io/scene_loader.hpp"

namespace sg::viewer {

LoadedScene loadViewerScene(const std::filesystem::path& path) {
    static const BehaviourRegistry registry = BehaviourRegistry::withBuiltins();
    std::vector<std::string> warnings;
    std::vector<std::filesystem::path> files;
    SceneLoadOptions options;
    options.warnings = &warnings;
    options.files = &files;
    Scene scene = loadScene(path, registry, options);
    return {std::move(scene), std::move(warnings), std::move(files)};
}

}  // namespace sg::viewer
