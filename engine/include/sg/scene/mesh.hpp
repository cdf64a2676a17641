// sg/scene/mesh.hpp: meshes that come with a scene (glTF), as opposed to the built-in shapes.
//
// A Mesh is glTF's mesh: primitives, each with its own geometry and material, plus default morph
// weights. Meshes are immutable once built and shared (std::shared_ptr<const Mesh>) by every
// node that instances them, and so is each primitive's geometry, so a renderer can key its GPU
// copies by the geometry's address.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <glm/mat4x4.hpp>

#include "sg/geometry/mesh_data.hpp"
#include "sg/scene/material.hpp"
#include "sg/scene/transform_handle.hpp"

namespace sg {

// The geometry is immutable and shared too: glTF meshes whose primitives use the same accessors
// (one shape's vertices under several materials, as sg export writes them) hold one MeshData,
// which memory, the import's budget and the renderer's GPU copies count once.
struct MeshPrimitive {
    MeshPrimitive() = default;
    MeshPrimitive(MeshData data, std::shared_ptr<const Material> material = nullptr)
        : geometry(std::make_shared<const MeshData>(std::move(data))),
          material(std::move(material)) {}
    // Throws InvalidArgument for a null geometry.
    MeshPrimitive(std::shared_ptr<const MeshData> geometry,
                  std::shared_ptr<const Material> material);

    // Null only when assigned so: the exporter and the renderer refuse such a primitive, naming
    // it, and sg::localBounds counts it as no vertices.
    std::shared_ptr<const MeshData> geometry = std::make_shared<const MeshData>();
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
