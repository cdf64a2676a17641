#include "render/pbr_program.hpp"

#include <cmath>
#include <string>
#include <string_view>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "render/shader_sources.hpp"

namespace sg::render {

glm::mat3 uvTransformMatrix(const TextureTransform& t) {
    const float c = std::cos(t.rotation), s = std::sin(t.rotation);
    const glm::mat3 translation(1, 0, 0, 0, 1, 0, t.offset.x, t.offset.y, 1);
    // Counter-clockwise in UV space, where v points down: u' = c u + s v, v' = -s u + c v. The
    // extension's GLSL listing has the transpose; its prose, its example, Khronos' sample model
    // (glTF issue 1563) and the other viewers use this one.
    const glm::mat3 rotation(c, -s, 0, s, c, 0, 0, 0, 1);  // columns
    const glm::mat3 scale(t.scale.x, 0, 0, 0, t.scale.y, 0, 0, 0, 1);
    return translation * rotation * scale;
}

std::array<const TextureSlot*, kTextureSlots> textureSlots(const Material& m) {
    return {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture, &m.occlusionTexture,
            &m.emissiveTexture};
}

namespace {

std::string pbrFragment(LightUniforms::Lights lights) {
    const std::string_view source = embeddedShader("pbr.frag");
    return lights == LightUniforms::Lights::All ? std::string(source)
                                                : withDefine(source, "SG_KEY_LIGHT_ONLY");
}

}  // namespace

PbrProgram::PbrProgram(const gl::Functions& gl, LightUniforms::Lights lights)
    : gl_(gl),
      program_(gl, "pbr.vert", embeddedShader("pbr.vert"), "pbr.frag", pbrFragment(lights),
               "lights.frag", embeddedShader("lights.frag")),
      lights_(gl, program_, lights) {
    const ShaderProgram& p = program_;
    u_ = {.viewProjection = p.uniform("uViewProjection"),
          .world = p.uniform("uWorld"),
          .normalMatrix = p.uniform("uNormalMatrix"),
          .mirrorSign = p.uniform("uMirrorSign"),
          .hasColors = p.uniform("uHasColors"),
          .skinned = p.uniform("uSkinned"),
          .itemBase = p.uniform("uItemBase"),
          .jointCount = p.uniform("uJointCount"),
          .morphTargets = p.uniform("uMorphTargets"),
          .vertexCount = p.uniform("uVertexCount"),
          .baseColorFactor = p.uniform("uBaseColorFactor"),
          .metallicFactor = p.uniform("uMetallicFactor"),
          .roughnessFactor = p.uniform("uRoughnessFactor"),
          .emissiveFactor = p.uniform("uEmissiveFactor"),
          .normalScale = p.uniform("uNormalScale"),
          .occlusionStrength = p.uniform("uOcclusionStrength"),
          .alphaMode = p.uniform("uAlphaMode"),
          .alphaCutoff = p.uniform("uAlphaCutoff"),
          .unlit = p.uniform("uUnlit"),
          .hasNormalTexture = p.uniform("uHasNormalTexture"),
          .hasTangents = p.uniform("uHasTangents"),
          .texCoordSet = p.uniform("uTexCoordSet"),
          .uvTransform = p.uniform("uUvTransform"),
          .ambient = p.uniform("uAmbient"),
          .cameraPosition = p.uniform("uCameraPosition"),
          .orthographic = p.uniform("uOrthographic"),
          .toCamera = p.uniform("uToCamera")};
    gl_.UseProgram(p.id());
    const char* samplers[kTextureSlots] = {"uBaseColorTexture", "uMetallicRoughnessTexture",
                                           "uNormalTexture", "uOcclusionTexture",
                                           "uEmissiveTexture"};
    for (int unit = 0; unit < kTextureSlots; ++unit)
        gl_.Uniform1i(p.uniform(samplers[unit]), unit);
    gl_.Uniform1i(p.uniform("uItemData"), kItemDataUnit);
    gl_.Uniform1i(p.uniform("uMorphDeltas"), kMorphUnit);
    gl_.UseProgram(0);
}

void PbrProgram::setFrame(const PbrFrameState& state, const DirectionalLight& key,
                          std::span<const PunctualLight> lights) const {
    gl_.UniformMatrix4fv(u_.viewProjection, 1, GL_FALSE, glm::value_ptr(state.viewProjection));
    gl_.Uniform3fv(u_.cameraPosition, 1, glm::value_ptr(state.cameraPosition));
    gl_.Uniform1i(u_.orthographic, state.orthographic ? 1 : 0);
    gl_.Uniform3fv(u_.toCamera, 1, glm::value_ptr(state.toCamera));
    gl_.Uniform3fv(u_.ambient, 1, glm::value_ptr(state.ambient));

    lights_.set(key, lights);
}

void PbrProgram::setMaterial(const Material& m) const {
    gl_.Uniform4fv(u_.baseColorFactor, 1, glm::value_ptr(m.baseColorFactor));
    gl_.Uniform1f(u_.metallicFactor, m.metallicFactor);
    gl_.Uniform1f(u_.roughnessFactor, m.roughnessFactor);
    gl_.Uniform3fv(u_.emissiveFactor, 1, glm::value_ptr(m.emissiveFactor));
    gl_.Uniform1f(u_.normalScale, m.normalTexture.scale);
    // A missing occlusion texture reads white, which any strength leaves at "not occluded".
    gl_.Uniform1f(u_.occlusionStrength, m.occlusionTexture.scale);
    gl_.Uniform1i(u_.alphaMode, GLint(m.alphaMode));
    gl_.Uniform1f(u_.alphaCutoff, m.alphaCutoff);
    gl_.Uniform1i(u_.unlit, m.unlit ? 1 : 0);
    gl_.Uniform1i(u_.hasNormalTexture, m.normalTexture.texture != nullptr ? 1 : 0);
    std::array<GLint, kTextureSlots> sets{};
    std::array<glm::mat3, kTextureSlots> transforms{};
    const auto slots = textureSlots(m);
    for (int i = 0; i < kTextureSlots; ++i) {
        sets[i] = slots[i]->texCoord == 1 ? 1 : 0;
        transforms[i] = uvTransformMatrix(slots[i]->transform);
    }
    gl_.Uniform1iv(u_.texCoordSet, kTextureSlots, sets.data());
    gl_.UniformMatrix3fv(u_.uvTransform, kTextureSlots, GL_FALSE, glm::value_ptr(transforms[0]));
}

void PbrProgram::setItem(const PbrItemState& item) const {
    gl_.UniformMatrix4fv(u_.world, 1, GL_FALSE, glm::value_ptr(item.world));
    const glm::mat3 normals = normalMatrix(item.world);
    gl_.UniformMatrix3fv(u_.normalMatrix, 1, GL_FALSE, glm::value_ptr(normals));
    gl_.Uniform1i(u_.hasColors, item.hasColors ? 1 : 0);
    gl_.Uniform1i(u_.hasTangents, item.hasTangents ? 1 : 0);
    gl_.Uniform1f(u_.mirrorSign, item.mirrored ? -1.0f : 1.0f);
    gl_.Uniform1i(u_.skinned, item.jointCount > 0 ? 1 : 0);
    gl_.Uniform1i(u_.jointCount, item.jointCount);
    gl_.Uniform1i(u_.morphTargets, item.morphTargets);
    gl_.Uniform1i(u_.vertexCount, item.vertexCount);
    gl_.Uniform1i(u_.itemBase, item.itemBase);
}

}  // namespace sg::render
