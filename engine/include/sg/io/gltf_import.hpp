// sg/io/gltf_import.hpp: glTF 2.0 files (.gltf with external files or data URIs, .glb) into Scenes.
//
// What is imported, what is checked and what is refused is in docs/gltf.md. In short: the file is
// parsed (tinygltf), then validated as a whole (every index, every byte span, the node graph,
// numbers, images) before anything is built, then built into the scene. Errors are ParseError
// (Unsupported for a required extension we lack, IoError for an unreadable top-level file) with
// the message "<file>: <JSON pointer>: <what>", e.g.
//     "box.gltf: /nodes/3/children/0: node 7 already has parent 2".
// Loading stops at the first error. A failed import leaves the scene it was given untouched.
//
// Pitfalls:
//   - glTF is right-handed, +Y up, like us: nothing is converted. Cameras look down -Z.
//   - Animations run as one GltfAnimation behaviour (sg/behaviours/gltf_animation.hpp) on the
//     import's root node: every clip at once, looping, driven by scene time.
//   - Names are glTF's; an unnamed node becomes "node<i>", and a '/' in a name becomes '_' so
//     that every node has a path (two siblings may still share a name: find() takes the first).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sg/io/scene_loader.hpp"
#include "sg/scene/scene.hpp"

namespace sg {

// The .glb or .gltf file and every external file it names are refused past this size.
inline constexpr std::size_t kMaxGltfFileBytes = std::size_t(1) << 30;
// Nesting of JSON arrays and objects (checked on the raw text before it is parsed).
inline constexpr std::size_t kMaxGltfJsonDepth = 64;
// Elements of an accessor with no bufferView (all zeros plus sparse values), which no byte in the
// file backs, so the count alone could ask for any amount of memory.
inline constexpr std::size_t kMaxGltfUnbackedElements = std::size_t(1) << 24;

struct GltfImportOptions {
    GltfSceneChoice scene;                         // default: the file's "scene", else scene 0
    std::vector<std::string>* warnings = nullptr;  // appended to, "<file>: <pointer>: <what>"
};

// A fresh scene with one root named after the file (its stem), holding the chosen scene's roots.
Scene importGltf(const std::filesystem::path& path, const GltfImportOptions& options = {});

// The same from bytes already in memory (.glb or .gltf text, told apart by the GLB magic).
// `sourceName` starts messages and names the root (its stem). External files are looked up in
// `baseDirectory`; when it is empty they are refused (data URIs and the GLB chunk still work).
Scene importGltfFromMemory(std::span<const std::uint8_t> bytes, std::string_view sourceName,
                           const std::filesystem::path& baseDirectory = {},
                           const GltfImportOptions& options = {});

// Into an existing scene: the chosen scene's roots become the last children of `parent` (which
// must be alive, in `scene`), and a GltfAnimation is added to `parent` when the file has
// animations. Everything is validated and decoded before `scene` is touched.
void importGltfInto(Scene& scene, const Transform& parent, const std::filesystem::path& path,
                    const GltfImportOptions& options = {});

}  // namespace sg
