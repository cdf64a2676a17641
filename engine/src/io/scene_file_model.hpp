// Private: a scene file's "model" key, a glTF file placed under a node (docs/scene-format.md,
// "Models"). The path is checked as the glTF importer checks its file URIs (relative, no "..",
// inside the scene file's folder, a regular file), then imported with importGltfInto(); an error
// inside the model is a failure at the "model" key that carries the glTF's own message.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/json_reader.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/scene/scene.hpp"

namespace sg::scenefile {

// Imports the model named by `model` (the node's "model" value; `sceneChoice` its "scene", if
// any) as the last children of `node`. Returns the names of the nodes it added there.
std::vector<std::string> importModel(Scene& scene, const Transform& node,
                                     const json::JsonValue& model,
                                     const std::optional<json::JsonValue>& sceneChoice,
                                     const SceneFileOptions& options);

}  // namespace sg::scenefile
