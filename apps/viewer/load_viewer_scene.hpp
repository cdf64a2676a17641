// apps/viewer/load_viewer_scene.hpp: the one function through which sgview opens a file.
//
// The command line, keys 1-4, Home (reload), dropped files and the File menu all come here, so
// every way of opening a file accepts the same kinds and fails the same way. The kind is chosen
// by extension through sg::loadScene (sg/io/scene_loader.hpp): .json scene files and .gltf/.glb
// glTF files. A failure throws sg::Error and builds nothing; the viewer shows the message and
// keeps the scene it had.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sg/scene/scene.hpp"

namespace sg::viewer {

struct LoadedScene {
    Scene scene;
    std::vector<std::string> warnings;  // things the loader skipped, one message each
    // Every file the load read (sg::SceneLoadOptions::files), which a scripted run's outputs
    // must not replace.
    std::vector<std::filesystem::path> files;
};

// Behaviours come from BehaviourRegistry::withBuiltins(). Throws what sg::loadScene throws:
// ParseError, IoError, Unsupported (naming the extensions that work).
LoadedScene loadViewerScene(const std::filesystem::path& path);

}  // namespace sg::viewer
