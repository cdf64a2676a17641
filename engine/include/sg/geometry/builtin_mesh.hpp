// sg/geometry/builtin_mesh.hpp: the primitive shapes every scene can use without asset files.
//
// Sizes follow Unity's primitives so that scenes and exercises translate one to one:
//   cube      1 x 1 x 1, centred on the origin
//   plane     10 x 10 in XZ at y = 0, facing +Y (visible from above only unless double-sided)
//   quad      1 x 1 in XY at z = 0, facing +Z (toward a default camera)
//   sphere    diameter 1, centred
//   capsule   height 2 along Y (y in -1..1), radius 0.5
//   cylinder  height 2 along Y (y in -1..1), diameter 1, flat caps
// Closed shapes (all but plane and quad) have outward normals; see mesh_data.hpp for winding.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <glm/vec3.hpp>

#include "sg/geometry/bounds.hpp"
#include "sg/geometry/mesh_data.hpp"

namespace sg {

enum class BuiltinMesh : std::uint8_t { Cube, Plane, Quad, Sphere, Capsule, Cylinder };

inline constexpr std::array kBuiltinMeshes = {BuiltinMesh::Cube,    BuiltinMesh::Plane,
                                              BuiltinMesh::Quad,    BuiltinMesh::Sphere,
                                              BuiltinMesh::Capsule, BuiltinMesh::Cylinder};

// Lower-case names as scene files spell them: "cube", "plane", ... and back. The parse is
// exact (no case folding) so that one spelling is canonical.
std::string_view builtinMeshName(BuiltinMesh mesh);
std::optional<BuiltinMesh> builtinMeshFromName(std::string_view name);

// Whether the shape encloses a volume: back faces of closed shapes are never visible from
// outside, which is what makes back-face culling safe for them.
bool isClosed(BuiltinMesh mesh);

// Generates the shape on the CPU. Curved shapes use a fixed tessellation (32 segments around
// the axis), so the result is the same on every call and platform.
MeshData makeBuiltinMesh(BuiltinMesh mesh);

// The axis-aligned box around the shape's vertices, in the shape's own frame (the cube's is
// -0.5..0.5 on each axis, the plane's has zero height). Taken from the generated vertices, so it
// always matches what is drawn; computed once for all six shapes, on the first call. For
// picking, framing and culling. InvalidArgument for a value outside the enum.
const Bounds& builtinMeshBounds(BuiltinMesh mesh);

}  // namespace sg
