#include "render/gpu_primitive.hpp"

#include <algorithm>
#include <climits>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec4.hpp>

#include "sg/core/error.hpp"

namespace sg::render {

namespace {

GLenum glMode(PrimitiveMode mode) {
    switch (mode) {
        case PrimitiveMode::Points:
            return GL_POINTS;
        case PrimitiveMode::Lines:
            return GL_LINES;
        case PrimitiveMode::Triangles:
            break;
    }
    return GL_TRIANGLES;
}

// Appends each attribute's bytes to one buffer and remembers where each block starts.
class BlockWriter {
  public:
    template <typename T>
    std::size_t add(const std::vector<T>& values) {
        const std::size_t offset = bytes_.size();
        const auto* first = reinterpret_cast<const std::uint8_t*>(values.data());
        bytes_.insert(bytes_.end(), first, first + values.size() * sizeof(T));
        return offset;
    }
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }

  private:
    std::vector<std::uint8_t> bytes_;
};

// Per vertex and target, three texels: position, normal and tangent offsets (zero where the
// target leaves that attribute alone). pbr.vert reads texel (target * vertices + vertex) * 3 + k.
std::vector<glm::vec4> morphTexels(const MeshData& mesh) {
    const std::size_t vertices = mesh.vertexCount();
    std::vector<glm::vec4> texels(mesh.morphTargets.size() * vertices * 3, glm::vec4(0.0f));
    for (std::size_t t = 0; t < mesh.morphTargets.size(); ++t) {
        const MorphTarget& target = mesh.morphTargets[t];
        const auto fill = [&](const std::vector<glm::vec3>& deltas, std::size_t k) {
            for (std::size_t v = 0; v < deltas.size(); ++v)
                texels[(t * vertices + v) * 3 + k] = glm::vec4(deltas[v], 0.0f);
        };
        fill(target.positions, 0);
        fill(target.normals, 1);
        fill(target.tangents, 2);
    }
    return texels;
}

}  // namespace

GpuPrimitive::GpuPrimitive(const gl::Functions& gl, const MeshData& mesh, const std::string& where)
    : gl_(gl) {
    const std::string problem = describeMeshDataProblem(mesh);
    if (!problem.empty())
        throw Error(ErrorCode::InvalidArgument, where + ": " + problem);
    const std::size_t vertices = mesh.vertexCount();
    const std::size_t drawn = mesh.indices.empty() ? vertices : mesh.indices.size();
    if (vertices > std::size_t(INT_MAX) || drawn > std::size_t(INT_MAX) ||
        mesh.morphTargets.size() > std::size_t(INT_MAX) / std::max<std::size_t>(vertices * 3, 1)) {
        throw Error(ErrorCode::InvalidArgument, where + ": " + std::to_string(vertices) +
                                                    " vertices and " + std::to_string(drawn) +
                                                    " indices are more than one draw can take");
    }
    mode_ = glMode(mesh.mode);
    count_ = GLsizei(drawn);
    indexed_ = !mesh.indices.empty();
    vertexCount_ = int(vertices);
    hasTangents_ = !mesh.tangents.empty();
    hasColors_ = !mesh.colors.empty();
    hasSkin_ = !mesh.joints.empty();
    morphTargets_ = int(mesh.morphTargets.size());
    for (std::size_t v = 0; v < mesh.joints.size(); ++v) {
        for (int k = 0; k < 4; ++k) {
            if (mesh.weights[v][k] != 0.0f)
                maxJoint_ = std::max<std::uint32_t>(maxJoint_, mesh.joints[v][k]);
        }
    }
    if (vertices != 0) {
        glm::vec3 lo = mesh.positions[0], hi = mesh.positions[0];
        for (const glm::vec3& p : mesh.positions) {
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
        center_ = 0.5f * (lo + hi);
    }

    // Checked before anything is allocated: a throw from a constructor runs no destructor.
    const std::vector<glm::vec4> texels = morphTexels(mesh);
    if (morphTargets_ != 0) {
        GLint maxTexels = 0;
        gl_.GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
        if (texels.size() > std::size_t(std::max(maxTexels, 0))) {
            throw Error(ErrorCode::Unsupported,
                        where + ": " + std::to_string(morphTargets_) + " morph targets of " +
                            std::to_string(vertices) + " vertices need " +
                            std::to_string(texels.size()) + " texels, past this driver's " +
                            std::to_string(maxTexels));
        }
    }

    BlockWriter blocks;
    const std::size_t positions = blocks.add(mesh.positions);
    const std::size_t normals = blocks.add(mesh.normals);
    const std::size_t tangents = blocks.add(mesh.tangents);
    const std::size_t texcoords0 = blocks.add(mesh.texcoords0);
    const std::size_t texcoords1 = blocks.add(mesh.texcoords1);
    const std::size_t colors = blocks.add(mesh.colors);
    const std::size_t joints = blocks.add(mesh.joints);
    const std::size_t weights = blocks.add(mesh.weights);

    gl_.GenVertexArrays(1, &vertexArray_);
    gl_.GenBuffers(1, &vertexBuffer_);
    gl_.BindVertexArray(vertexArray_);
    gl_.BindBuffer(GL_ARRAY_BUFFER, vertexBuffer_);
    gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(blocks.bytes().size()), blocks.bytes().data(),
                   GL_STATIC_DRAW);
    const auto floats = [&](GLuint location, GLint size, bool present, std::size_t offset) {
        if (!present)
            return;
        gl_.EnableVertexAttribArray(location);
        gl_.VertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, 0,
                                reinterpret_cast<const void*>(offset));
    };
    floats(pbr_attribute::kPosition, 3, true, positions);
    floats(pbr_attribute::kNormal, 3, true, normals);
    floats(pbr_attribute::kTangent, 4, hasTangents_, tangents);
    floats(pbr_attribute::kTexcoord0, 2, !mesh.texcoords0.empty(), texcoords0);
    floats(pbr_attribute::kTexcoord1, 2, !mesh.texcoords1.empty(), texcoords1);
    floats(pbr_attribute::kColor, 4, hasColors_, colors);
    floats(pbr_attribute::kWeights, 4, hasSkin_, weights);
    if (hasSkin_) {
        gl_.EnableVertexAttribArray(pbr_attribute::kJoints);
        gl_.VertexAttribIPointer(pbr_attribute::kJoints, 4, GL_UNSIGNED_SHORT, 0,
                                 reinterpret_cast<const void*>(joints));
    }
    if (indexed_) {
        // The element buffer binding is vertex-array state, so it stays with this VAO.
        gl_.GenBuffers(1, &indexBuffer_);
        gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indexBuffer_);
        gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER,
                       GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)), mesh.indices.data(),
                       GL_STATIC_DRAW);
    }
    gl_.BindVertexArray(0);
    gl_.BindBuffer(GL_ARRAY_BUFFER, 0);

    if (morphTargets_ != 0) {
        gl_.GenBuffers(1, &morphBuffer_);
        gl_.BindBuffer(GL_TEXTURE_BUFFER, morphBuffer_);
        gl_.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(texels.size() * sizeof(glm::vec4)),
                       texels.data(), GL_STATIC_DRAW);
        gl_.BindBuffer(GL_TEXTURE_BUFFER, 0);
        gl_.GenTextures(1, &morphTexture_);
        gl_.BindTexture(GL_TEXTURE_BUFFER, morphTexture_);
        gl_.TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, morphBuffer_);
        gl_.BindTexture(GL_TEXTURE_BUFFER, 0);
    }
}

GpuPrimitive::~GpuPrimitive() {
    gl_.DeleteTextures(1, &morphTexture_);
    gl_.DeleteBuffers(1, &morphBuffer_);
    gl_.DeleteVertexArrays(1, &vertexArray_);
    gl_.DeleteBuffers(1, &vertexBuffer_);
    gl_.DeleteBuffers(1, &indexBuffer_);
}

void GpuPrimitive::draw() const {
    if (count_ == 0)
        return;
    gl_.BindVertexArray(vertexArray_);
    if (indexed_) {
        gl_.DrawElements(mode_, count_, GL_UNSIGNED_INT, nullptr);
    } else {
        gl_.DrawArrays(mode_, 0, count_);
    }
}

}  // namespace sg::render
