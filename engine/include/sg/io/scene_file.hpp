// sg/io/scene_file.hpp: scene files (assets/scenes/*.json) into Scenes.
//
// The format is documented in docs/scene-format.md. Loading checks everything before it hands a
// scene back: an error is a ParseError whose message names the file, the JSON pointer and what is
// wrong ("simple_solar.json: /nodes/0/children/1/behaviours/0/objectToOrbit: no node at
// path 'SimpleSolar/Sunn'"; the whole document's pointer prints as "(root)"). The scene is built
// into a fresh Scene that is returned only on success, so a failed load leaves nothing half-built.
//
// A node may place a glTF model ("model": "models/robot.gltf", relative to the scene file's
// folder and inside it), and the document's "attach" list adds behaviours to nodes inside models
// and overrides their transforms, by path. An error inside the model carries the glTF's own
// message: "scene.json: /nodes/0/model: models/robot.gltf: /nodes/3/children/0: ...".
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/scene/scene.hpp"

namespace sg {

// Larger texts are refused before parsing; deeper nesting is refused while parsing (each level
// of the node hierarchy takes two: the "children" array and the node object).
inline constexpr std::size_t kMaxSceneFileBytes = std::size_t(16) << 20;
inline constexpr std::size_t kMaxSceneFileDepth = 256;

struct SceneFileOptions {
    // The folder "model" paths are resolved in (empty: the current directory). Unset, as for a
    // text that comes from no file, a "model" is an error.
    std::optional<std::filesystem::path> modelFolder;
    // Appended to (the glTF importer's warnings, "<gltf file>: <pointer>: <what>") as each model
    // loads, so warnings of the models before a failure are kept; dropped when null.
    std::vector<std::string>* warnings = nullptr;
    // Appended to (GltfImportOptions::files) as each model loads: the model's file and the
    // external files it reads; dropped when null.
    std::vector<std::filesystem::path>* files = nullptr;
};

// `sourceName` is the file name messages start with. Behaviour types are looked up in
// `registry` (BehaviourRegistry::withBuiltins() for the lecture's five).
Scene parseSceneFile(std::string_view json, std::string_view sourceName,
                     const BehaviourRegistry& registry, const SceneFileOptions& options = {});
// Messages name the file as `path` spells it; models are resolved in the file's folder.
// IoError when the file cannot be read, or is no regular file (sg/io/regular_file.hpp: a named
// pipe is refused before it is opened, which would wait for a writer). `files`, when set, is
// appended `path` and then what SceneFileOptions::files lists.
Scene loadSceneFile(const std::filesystem::path& path, const BehaviourRegistry& registry,
                    std::vector<std::string>* warnings = nullptr,
                    std::vector<std::filesystem::path>* files = nullptr);

}  // namespace sg
