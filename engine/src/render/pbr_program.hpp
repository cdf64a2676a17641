// render/pbr_program.hpp (private): pbr.vert + pbr.frag (and lights.frag) with their uniforms,
// set in three groups: once per frame (camera, lights), per material, and per item.
//
// Texture units are fixed: 0..4 the material's five textures (kTextureSlots order), 5 the
// frame's per-item data (joints, morph weights), 6 the primitive's morph offsets. Sampler
// uniforms of different types must never share a unit, which the fixed plan guarantees.
#pragma once

#include <array>
#include <span>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "render/light_uniforms.hpp"
#include "render/shader_program.hpp"
#include "sg/render/frame.hpp"
#include "sg/scene/material.hpp"

namespace sg::render {

inline constexpr int kTextureSlots =
    5;  // base colour, metallic-roughness, normal, occlusion, emissive
inline constexpr GLint kItemDataUnit = 5;
inline constexpr GLint kMorphUnit = 6;

// KHR_texture_transform as a 3x3 matrix, T * R * S (the rotation as the extension's prose and
// example define it; see the .cpp).
glm::mat3 uvTransformMatrix(const TextureTransform& transform);

// The material's texture slots in texture-unit order.
std::array<const TextureSlot*, kTextureSlots> textureSlots(const Material& material);

struct PbrFrameState {
    glm::mat4 viewProjection{1.0f};
    glm::vec3 cameraPosition{0.0f};
    bool orthographic = false;
    glm::vec3 toCamera{0.0f, 0.0f, 1.0f};  // orthographic only
    glm::vec3 ambient{0.0f};
};

// Per item: where its joints and weights start in the per-item buffer texture.
struct PbrItemState {
    glm::mat4 world{1.0f};
    bool hasColors = false;
    bool hasTangents = false;
    // Whether world * skin has a negative determinant: the normal map's bitangent turns over.
    bool mirrored = false;
    int jointCount = 0;  // 0: not skinned
    int morphTargets = 0;
    int vertexCount = 0;
    int itemBase = 0;  // texel index
};

class PbrProgram {
  public:
    // Compiles and links (ParseError with the log on failure) and fixes the texture units;
    // KeyOnly compiles pbr.frag with SG_KEY_LIGHT_ONLY, without the loop over further lights.
    explicit PbrProgram(const gl::Functions& gl,
                        LightUniforms::Lights lights = LightUniforms::Lights::All);

    GLuint id() const { return program_.id(); }
    // The key light (skipped when black) and the others (see light_uniforms.hpp).
    // Expects the program in use and lights already checked (checkLights()).
    void setFrame(const PbrFrameState& state, const DirectionalLight& key,
                  std::span<const PunctualLight> lights) const;
    void setMaterial(const Material& material) const;
    void setItem(const PbrItemState& item) const;

  private:
    const gl::Functions& gl_;
    ShaderProgram program_;
    LightUniforms lights_;  // after program_, whose locations it looks up
    struct Locations {
        GLint viewProjection, world, normalMatrix, mirrorSign, hasColors, skinned, itemBase,
            jointCount, morphTargets, vertexCount;
        GLint baseColorFactor, metallicFactor, roughnessFactor, emissiveFactor, normalScale,
            occlusionStrength, alphaMode, alphaCutoff, unlit, hasNormalTexture, hasTangents,
            texCoordSet, uvTransform;
        GLint ambient, cameraPosition, orthographic, toCamera;
    } u_{};
};

}  // namespace sg::render
