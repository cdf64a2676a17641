// Private: the glTF import's second stage: everything the scene will hold, decoded from the
// validated model into engine types (meshes, materials with decoded images, skins' matrices,
// animation keyframes) with the checks that need the data bytes, all before the scene is touched.
// The third stage (gltf_build.cpp) only creates nodes and hangs these on them.
#pragma once

#include <memory>
#include <vector>

#include <tiny_gltf.h>
#include <glm/mat4x4.hpp>

#include "io/gltf_context.hpp"
#include "io/gltf_parse.hpp"
#include "sg/behaviours/gltf_animation.hpp"
#include "sg/scene/material.hpp"
#include "sg/scene/mesh.hpp"

namespace sg::gltf {

// One per glTF material (gltf_material.cpp); images are decoded once and shared.
std::vector<std::shared_ptr<const Material>> prepareMaterials(const ParsedGltf& parsed,
                                                              const Context& context);

// One per glTF mesh (gltf_mesh.cpp): every primitive as MeshData (lists only, normals generated
// flat where missing), index values checked against the vertex count.
std::vector<std::shared_ptr<const Mesh>> prepareMeshes(
    const ParsedGltf& parsed, const std::vector<std::shared_ptr<const Material>>& materials,
    const Context& context);

// An animation clip whose channels name glTF node indices, bound to Transforms when built.
struct PreparedChannel {
    int node = -1;
    AnimationPath path = AnimationPath::Translation;
    std::size_t sampler = 0;
};
struct PreparedClip {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<PreparedChannel> channels;
    double duration = 0.0;
};

// gltf_animation_import.cpp: times finite, >= 0 and strictly increasing, values finite.
std::vector<PreparedClip> prepareAnimations(const ParsedGltf& parsed, const Context& context);

// The inverse bind matrices of every skin (identity where the file has none), finite.
std::vector<std::vector<glm::mat4>> prepareSkinMatrices(const ParsedGltf& parsed,
                                                        const Context& context);

}  // namespace sg::gltf
