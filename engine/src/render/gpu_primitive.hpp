// render/gpu_primitive.hpp (private): one glTF mesh primitive (a MeshData with every attribute)
// uploaded to the GPU for the PBR program.
//
// Each attribute the mesh has goes into one vertex buffer, one block after another, at the
// locations below; attributes it lacks stay disabled and the shaders are told so by uniforms
// (a disabled attribute reads as (0, 0, 0, 1), which would make a missing COLOR_0 black).
// Morph targets go into a buffer texture (see pbr.vert), read with gl_VertexID, so any number
// of targets costs no attribute slots.
//
// Pitfalls:
//  - gl_VertexID in an indexed draw is the index value, which is what the morph lookup needs; a
//    base-vertex draw would break that, so none is used.
//  - The buffers are sized from the MeshData once; the MeshData must not change afterwards
//    (meshes are immutable, see sg/scene/mesh.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "sg/geometry/mesh_data.hpp"
#include "sg/render/gl_functions.hpp"

namespace sg::render {

// Attribute locations shared with pbr.vert.
namespace pbr_attribute {
inline constexpr GLuint kPosition = 0;
inline constexpr GLuint kNormal = 1;
inline constexpr GLuint kTangent = 2;
inline constexpr GLuint kTexcoord0 = 3;
inline constexpr GLuint kTexcoord1 = 4;
inline constexpr GLuint kColor = 5;
inline constexpr GLuint kJoints = 6;  // integer attribute (glVertexAttribIPointer)
inline constexpr GLuint kWeights = 7;
}  // namespace pbr_attribute

class GpuPrimitive {
  public:
    // Uploads `mesh`. Throws InvalidArgument (prefixed with `where`) for a mesh that
    // describeMeshDataProblem() rejects or that is too large for GLsizei counts, and Unsupported
    // when its morph targets exceed the driver's buffer-texture size. Needs the context current
    // here and in the destructor.
    GpuPrimitive(const gl::Functions& gl, const MeshData& mesh, const std::string& where);
    ~GpuPrimitive();
    GpuPrimitive(const GpuPrimitive&) = delete;
    GpuPrimitive& operator=(const GpuPrimitive&) = delete;

    bool hasTangents() const { return hasTangents_; }
    bool hasColors() const { return hasColors_; }
    bool hasSkin() const { return hasSkin_; }  // JOINTS_0 and WEIGHTS_0
    // The largest joint index any vertex uses with a nonzero weight (0 without a skin).
    std::uint32_t maxJoint() const { return maxJoint_; }
    int morphTargetCount() const { return morphTargets_; }
    int vertexCount() const { return vertexCount_; }
    // Triangles one draw() rasterizes (0 for points and lines), for the renderer's stats.
    long long triangleCount() const { return mode_ == GL_TRIANGLES ? count_ / 3 : 0; }
    // Points, lines or triangles one draw() sets up: what the queue throttle counts.
    long long primitiveCount() const {
        return mode_ == GL_TRIANGLES ? count_ / 3 : mode_ == GL_LINES ? count_ / 2 : count_;
    }
    GLuint morphTexture() const { return morphTexture_; }  // 0 without targets
    // The centre of the bind-pose bounding box, for sorting blended items by depth.
    const glm::vec3& center() const { return center_; }

    // Binds the vertex array and draws with the current program and state.
    void draw() const;

  private:
    const gl::Functions& gl_;
    GLuint vertexArray_ = 0;
    GLuint vertexBuffer_ = 0;
    GLuint indexBuffer_ = 0;
    GLuint morphBuffer_ = 0;
    GLuint morphTexture_ = 0;
    GLenum mode_ = GL_TRIANGLES;
    GLsizei count_ = 0;  // indices, or vertices when the mesh has no indices
    bool indexed_ = false;
    bool hasTangents_ = false;
    bool hasColors_ = false;
    bool hasSkin_ = false;
    std::uint32_t maxJoint_ = 0;
    int morphTargets_ = 0;
    int vertexCount_ = 0;
    glm::vec3 center_{0.0f};
};

}  // namespace sg::render
