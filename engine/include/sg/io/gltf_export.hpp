// sg/io/gltf_export.hpp: writing a Scene as glTF 2.0 (.gltf or .glb), optionally with its
// behaviours' motion baked into animations. `sg export` is the command-line form.
//
// What is written (docs/gltf-export.md has the details and the round-trip guarantees):
//   - every node in hierarchy order with its name and local translation, rotation (unit, x y z w)
//     and scale, the tree as glTF children lists, the roots as the one scene;
//   - built-in shapes as glTF meshes (geometry shared per shape, one mesh per shape and colour)
//     with a metallic-roughness material of their colour (sRGB converted to linear);
//   - imported meshes (MeshComponent::asset) with all their attributes, morph targets, skins and
//     materials; textures as embedded PNG;
//   - cameras (perspective or orthographic) and lights (KHR_lights_punctual: the directional
//     light and point and spot lights);
//   - with a BakedAnimation, one animation of LINEAR channels for the nodes and paths that move.
// Output is deterministic: the same scene gives the same bytes. A .gltf file is self-contained:
// its buffer is embedded as a base64 data URI, so there is no sibling .bin to lose.
//
// Pitfalls:
//   - Behaviours are not glTF: without a bake only the current pose is written.
//   - bakeAnimation() runs the scene's behaviours, so the scene is at the bake's end time
//     afterwards; exportGltf() then writes the pose at the bake's start as the static pose (local
//     TRS and morph weights).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sg/io/input_script.hpp"
#include "sg/scene/scene.hpp"
#include "sg/scene/simulation.hpp"

namespace sg {

struct GltfBakeOptions {
    double start = 0.0;                  // seconds, >= the scene's time
    double end = 0.0;                    // seconds, >= start
    double fps = 30.0;                   // keys per second, > 0
    double dt = kDefaultTimeStep;        // simulation step between keys, as sg dump's --dt
    const InputScript* input = nullptr;  // key presses to replay (sg dump's --input); may be null
    // Appended to, one line each, "bakeAnimation(): ...": motion the bake leaves out (a
    // GltfAnimation channel of morph weights; only translation, rotation and scale are sampled).
    std::vector<std::string>* warnings = nullptr;
};

// One node's sampled motion, one value per BakedAnimation::times entry; a path whose value never
// changed is left empty. Rotations are sign-continuous (each key within 90 degrees of the
// quaternion before it in 4D, i.e. dot >= 0), so that glTF's slerp between keys takes the short
// way.
struct BakedTrack {
    TransformHandle node;
    std::vector<glm::vec3> translations;
    std::vector<glm::quat> rotations;
    std::vector<glm::vec3> scales;
};

struct BakedAnimation {
    std::vector<double> times;       // start, start + 1/fps, ..., and end if it is not on that grid
    std::vector<BakedTrack> tracks;  // hierarchy order; only nodes with a changing path
    // MeshComponent::morphWeights at start of every node with an imported mesh (empty: the
    // mesh's defaults). Weights are not sampled, but the static pose the export writes is the
    // one at start, weights included, not the ones the bake ended on.
    std::unordered_map<TransformHandle, std::vector<float>> startMorphWeights;
};

// Caps on a bake, so that a mistyped --fps or time range fails fast instead of filling memory.
inline constexpr std::size_t kMaxBakeKeys = 1'000'000;
inline constexpr std::size_t kMaxBakeSamples = 10'000'000;  // keys x nodes (40 bytes each)

// Simulates `scene` from its current time to options.end (one simulateThrough() run: simulate()'s
// steps of options.dt, counted from time 0, and their input, split at every key time, so that a
// key shows what `sg dump --time` shows, but for a press later in the step that the key splits:
// docs/gltf-export.md) and samples every node's local TRS at each key time. InvalidArgument for
// options out of range (non-finite, start before the scene's time, end before start, fps <= 0, more
// than the caps); Unsupported when a behaviour creates or destroys nodes during the bake.
BakedAnimation bakeAnimation(Scene& scene, const GltfBakeOptions& options);

enum class GltfContainer : std::uint8_t {
    Json,    // .gltf: JSON text, the buffer as a data URI
    Binary,  // .glb: the GLB container, JSON chunk then BIN chunk
};

struct GltfExportOptions {
    const BakedAnimation* animation = nullptr;  // null: no animation
    std::string animationName = "bake";
    std::string generator = "SceneGraph sg export";  // asset.generator
};

// The file's bytes. Throws InvalidArgument for data glTF cannot hold (an inconsistent mesh, a
// camera, light or material number outside glTF's range as sg's validator reads files, a skin
// joint outside the scene, a node with both a directional and a punctual light), NonFinite
// naming the node or mesh with a NaN or infinite value, OutOfRange for a node deeper than
// kMaxGltfNodeDepth or whose world matrix overflows floats, Unsupported for a file over
// kMaxGltfFileBytes: nothing that sg's importer would refuse.
// The scene is only read (its tree may rebuild its layout cache, as any traversal does).
std::vector<std::uint8_t> encodeGltf(const Scene& scene, GltfContainer container,
                                     const GltfExportOptions& options = {});

// Writes encodeGltf()'s bytes to `out`, the container chosen by the extension (.gltf or .glb, any
// case; Unsupported for others, as in loadScene()). The file is written beside `out` and renamed
// into place, so a failure leaves no half-written file. IoError when it cannot be written.
void exportGltf(const Scene& scene, const std::filesystem::path& out,
                const GltfExportOptions& options = {});

}  // namespace sg
