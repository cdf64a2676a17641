// sg/scene/mesh.hpp: meshes that come with a scene (glTF), as opposed to the built-in shapes.
//
// A Mesh is glTF's mesh: primitives, each with its own geometry and material, plus default morph
// weights. Meshes are immutable once built and shared (std::shared_ptr<const Mesh>) by every
// node that instances them, so a renderer can key its GPU copies by the Mesh's address.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sg/geometry/mesh_data.hpp"
#include "sg/scene/material.hpp"
#include "sg/scene/transform_handle.hpp"

namespace sg {

struct MeshPrimitive {
    MeshData geometry;
    std::shared_ptr<const Material> material;  // null: glTF's default material
};

struct Mesh {
    std::string name;
    std::vector<MeshPrimitive> primitives;
    std::vector<float> defaultWeights;  // one per morph target (glTF mesh.weights), else 0
};

// A glTF skin on the node that holds the skinned mesh: joint i's matrix is
// inverse(world of that node) * world(joints[i]) * inverseBindMatrices[i], which renderers apply
// per vertex (JOINTS_0 / WEIGHTS_0). The mesh node's own transform does not move skinned
// vertices, as glTF requires.
struct SkinComponent {
    std::vector<TransformHandle> joints;
    std::vector<glm::mat4> inverseBindMatrices;  // one per joint (identity when glTF has none)
};

}  // namespace sg
