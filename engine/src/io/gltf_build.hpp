// Private: the glTF import's last stage: nodes of the chosen scene as Transforms under a parent,
// with their meshes, cameras, lights, skins and morph weights, and one GltfAnimation. Whatever it
// finds wrong it finds before it creates the first node; if creating throws anyway (memory), the
// nodes it made are destroyed, so the scene is as it was.
#pragma once

#include "io/gltf_parse.hpp"
#include "io/gltf_prepare.hpp"
#include "sg/io/scene_loader.hpp"
#include "sg/scene/scene.hpp"

namespace sg::gltf {

struct PreparedGltf {
    std::vector<std::shared_ptr<const Material>> materials;
    std::vector<std::shared_ptr<const Mesh>> meshes;
    std::vector<PreparedClip> clips;
    std::vector<std::vector<glm::mat4>> skinMatrices;
};

// Parse, validate and prepare: everything but touching a scene.
struct LoadedGltf {
    ParsedGltf parsed;
    PreparedGltf prepared;
};
LoadedGltf loadGltf(std::span<const std::uint8_t> bytes, const Context& context,
                    std::span<std::uint8_t> editable = {});  // as parseGltf()

// Builds the chosen scene's nodes under `parent`; returns that scene's index (-1: the file has
// none).
int buildGltfScene(Scene& scene, const Transform& parent, const LoadedGltf& loaded,
                   const GltfSceneChoice& choice, const Context& context);

// The chosen scene's name, and what sg's exporter keeps in scenes[chosen].extras.sg (ambient and
// background, sRGB), read back into `scene`; for a file imported as a scene of its own, not into
// another one.
void readSceneExtras(Scene& scene, const tinygltf::Model& model, int chosen,
                     const Context& context);

}  // namespace sg::gltf
