#include "render/mesh_pass.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "render/camera_axis.hpp"
#include "render/finite.hpp"
#include "sg/core/error.hpp"

namespace sg::render {

namespace {

constexpr const char* kWhere = "Renderer::render()";

[[noreturn]] void fail(ErrorCode code, const std::string& what) {
    throw Error(code, std::string(kWhere) + ": " + what);
}

// glTF's default material: white, fully metallic and rough (glTF 2.0, 3.9.6).
const Material& defaultMaterial() {
    static const Material material;
    return material;
}

// Whether skinning with `joints` mirrors the geometry. glTF places a skinned mesh by its joint
// matrices alone (flattenScene gives such items an identity world), so a mirroring parent of
// the skeleton shows only here. Each vertex blends its own joints; a rig mirrors all of them or
// none, and for a mixed one the majority's sign keeps the most faces' outsides. A joint scaled
// to nothing (det 0) has no side and no vote.
bool skinMirrors(std::span<const glm::mat4> joints) {
    int vote = 0;
    for (const glm::mat4& joint : joints) {
        // In double, as isMirrored() does: float's determinant of a joint of extreme scale is
        // 0 or NaN.
        const double det = glm::determinant(glm::dmat3(glm::mat3(joint)));
        vote += det < 0.0 ? -1 : det > 0.0 ? 1 : 0;
    }
    return vote < 0;
}

// Draw order: opaque, then mask, then blend; blended items far to near. Stable, so opaque and
// masked items keep the frame's order (which keeps pictures reproducible for equal depths).
bool drawsBefore(AlphaMode aMode, float aDepth, AlphaMode bMode, float bDepth) {
    if (aMode != bMode)
        return int(aMode) < int(bMode);
    return aMode == AlphaMode::Blend && aDepth < bDepth;
}

}  // namespace

MeshPass::MeshPass(const gl::Functions& gl) : gl_(gl) {}

MeshPass::~MeshPass() {
    // The caches' GL objects go with their members; these two are ours.
    gl_.DeleteTextures(1, &itemTexture_);
    gl_.DeleteBuffers(1, &itemBuffer_);
}

void MeshPass::ensureResources(const Frame& frame) {
    // The program for this frame's lights, compiled when a frame first needs it.
    const bool keyOnly = frame.lights.empty();
    std::unique_ptr<PbrProgram>& program = keyOnly ? keyLightOnly_ : allLights_;
    if (program == nullptr) {
        program = std::make_unique<PbrProgram>(
            gl_, keyOnly ? LightUniforms::Lights::KeyOnly : LightUniforms::Lights::All);
    }
    if (white_ != nullptr)
        return;
    samplers_ = std::make_unique<SamplerObjects>(gl_);
    auto white = std::make_unique<GpuTexture>(gl_, makeImage(1, 1, {255, 255, 255, 255}), false,
                                              "MeshPass: the white texture");
    gl_.GenBuffers(1, &itemBuffer_);
    gl_.GenTextures(1, &itemTexture_);
    white_ = std::move(white);  // last: a throw above leaves the pass to try again
}

void MeshPass::prepare(const Frame& frame) {
    primitives_.sweep();
    textures_.sweep();
    draws_.clear();
    itemData_.clear();
    if (frame.meshItems.empty())
        return;
    ensureResources(frame);
    for (std::size_t i = 0; i < frame.meshItems.size(); ++i)
        prepareItem(frame, i);
    std::stable_sort(draws_.begin(), draws_.end(), [](const Draw& a, const Draw& b) {
        return drawsBefore(a.material->alphaMode, a.depth, b.material->alphaMode, b.depth);
    });
    if (itemData_.empty())
        itemData_.emplace_back(0.0f);  // a buffer texture needs a store, even an unread one
    GLint maxTexels = 0;
    gl_.GetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &maxTexels);
    if (itemData_.size() > std::size_t(std::max(maxTexels, 0))) {
        fail(ErrorCode::Unsupported, "the frame's joint matrices and morph weights need " +
                                         std::to_string(itemData_.size()) +
                                         " texels, past this driver's " +
                                         std::to_string(maxTexels));
    }
    // Orphaning the old store (BufferData) lets the driver hand this frame fresh memory.
    gl_.BindBuffer(GL_TEXTURE_BUFFER, itemBuffer_);
    gl_.BufferData(GL_TEXTURE_BUFFER, GLsizeiptr(itemData_.size() * sizeof(glm::vec4)),
                   itemData_.data(), GL_STREAM_DRAW);
    gl_.BindBuffer(GL_TEXTURE_BUFFER, 0);
    gl_.BindTexture(GL_TEXTURE_BUFFER, itemTexture_);
    gl_.TexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, itemBuffer_);
    gl_.BindTexture(GL_TEXTURE_BUFFER, 0);
}

void MeshPass::prepareItem(const Frame& frame, std::size_t index) {
    const MeshDrawItem& item = frame.meshItems[index];
    const std::string number = "mesh item " + std::to_string(index);
    if (item.mesh == nullptr)
        fail(ErrorCode::InvalidArgument, number + " has no mesh");
    const auto label = [&] {
        return number + " ('" + item.mesh->name + "', primitive " + std::to_string(item.primitive) +
               ")";
    };
    if (item.primitive >= item.mesh->primitives.size()) {
        fail(ErrorCode::InvalidArgument, label() + ": the mesh has " +
                                             std::to_string(item.mesh->primitives.size()) +
                                             " primitives");
    }
    const MeshPrimitive& primitive = item.mesh->primitives[item.primitive];
    if (primitive.geometry == nullptr)
        fail(ErrorCode::InvalidArgument, label() + " has no geometry");
    if (!isFinite(item.world))
        fail(ErrorCode::NonFinite, "the world matrix of " + label() + " is NaN or infinite");
    for (const glm::mat4& joint : item.joints) {
        if (!isFinite(joint))
            fail(ErrorCode::NonFinite, "a joint matrix of " + label() + " is NaN or infinite");
    }
    for (float weight : item.morphWeights) {
        if (!std::isfinite(weight))
            fail(ErrorCode::NonFinite, "a morph weight of " + label() + " is NaN or infinite");
    }

    // Keyed by the geometry, which meshes may share (one upload for every material it is drawn in).
    const GpuPrimitive& gpu = primitives_.get(primitive.geometry, 0, [&] {
        return std::make_unique<GpuPrimitive>(gl_, *primitive.geometry,
                                              std::string(kWhere) + ": " + label());
    });
    Draw draw;
    draw.item = &item;
    draw.mirrored = isMirrored(item.world);
    draw.gpu = &gpu;
    draw.material = primitive.material != nullptr ? primitive.material.get() : &defaultMaterial();
    draw.itemBase = int(itemData_.size());
    if (gpu.hasSkin() && !item.joints.empty()) {
        if (gpu.maxJoint() >= item.joints.size()) {
            fail(ErrorCode::InvalidArgument,
                 label() + " uses joint " + std::to_string(gpu.maxJoint()) + " but has " +
                     std::to_string(item.joints.size()) + " joint matrices");
        }
        draw.jointCount = int(item.joints.size());
        draw.mirrored = isMirrored(item.world) != skinMirrors(item.joints);
        for (const glm::mat4& joint : item.joints)
            itemData_.insert(itemData_.end(), {joint[0], joint[1], joint[2], joint[3]});
    }
    draw.morphTargets = gpu.morphTargetCount();
    for (int first = 0; first < draw.morphTargets; first += 4) {
        glm::vec4 four(0.0f);
        for (int k = 0; k < 4 && std::size_t(first + k) < item.morphWeights.size(); ++k)
            four[k] = item.morphWeights[std::size_t(first + k)];
        itemData_.push_back(four);
    }

    const auto slots = textureSlots(*draw.material);
    for (int unit = 0; unit < kTextureSlots; ++unit) {
        const TextureSlot& slot = *slots[std::size_t(unit)];
        if (slot.texture == nullptr || slot.texture->image == nullptr) {
            draw.textures[std::size_t(unit)] = white_->id();
            draw.samplers[std::size_t(unit)] = samplers_->get(Sampler{});
            continue;
        }
        // Base colour and emissive hold colour (sRGB); the others hold numbers (linear).
        const bool srgb = unit == 0 || unit == 4;
        const GpuTexture& texture = textures_.get(slot.texture->image, srgb ? 1 : 0, [&] {
            return std::make_unique<GpuTexture>(
                gl_, *slot.texture->image, srgb,
                std::string(kWhere) + ": " + label() + ", texture '" + slot.texture->name + "'");
        });
        draw.textures[std::size_t(unit)] = texture.id();
        draw.samplers[std::size_t(unit)] = samplers_->get(slot.texture->sampler);
    }
    draw.depth = (frame.view * item.world * glm::vec4(gpu.center(), 1.0f)).z;
    draws_.push_back(draw);
}

MeshPass::Counts MeshPass::draw(const Frame& frame, const glm::mat4& viewProjection,
                                const glm::mat4& cameraWorld, QueueThrottle& throttle) {
    Counts counts;
    if (draws_.empty())
        return counts;
    const PbrProgram& program = frame.lights.empty() ? *keyLightOnly_ : *allLights_;
    gl_.UseProgram(program.id());
    PbrFrameState state;
    state.viewProjection = viewProjection;
    state.cameraPosition = glm::vec3(cameraWorld[3]);
    state.orthographic = isOrthographic(frame.projection);
    state.toCamera = towardOrthographicCamera(cameraWorld);
    state.ambient = frame.ambient;
    program.setFrame(state, frame.light, frame.lights);
    gl_.ActiveTexture(GL_TEXTURE0 + kItemDataUnit);
    gl_.BindTexture(GL_TEXTURE_BUFFER, itemTexture_);

    const Material* current = nullptr;
    for (const Draw& draw : draws_) {
        const Material& material = *draw.material;
        if (material.alphaMode == AlphaMode::Blend) {
            // Colour: over. Alpha: the coverage that a later composite of the image needs.
            gl_.Enable(GL_BLEND);
            gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                  GL_ONE_MINUS_SRC_ALPHA);
            gl_.DepthMask(GL_FALSE);
        } else {
            gl_.Disable(GL_BLEND);
            gl_.DepthMask(GL_TRUE);
        }
        if (material.doubleSided) {
            gl_.Disable(GL_CULL_FACE);
        } else {
            gl_.Enable(GL_CULL_FACE);
        }
        // windsClockwise(), with the skin's mirror counted.
        gl_.FrontFace(draw.mirrored != isMirrored(frame.view) ? GL_CW : GL_CCW);
        if (&material != current) {
            program.setMaterial(material);
            current = &material;
        }
        for (int unit = 0; unit < kTextureSlots; ++unit) {
            gl_.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
            gl_.BindTexture(GL_TEXTURE_2D, draw.textures[std::size_t(unit)]);
            gl_.BindSampler(GLuint(unit), draw.samplers[std::size_t(unit)]);
        }
        gl_.ActiveTexture(GL_TEXTURE0 + kMorphUnit);
        gl_.BindTexture(GL_TEXTURE_BUFFER, draw.gpu->morphTexture());
        program.setItem({.world = draw.item->world,
                         .hasColors = draw.gpu->hasColors(),
                         .hasTangents = draw.gpu->hasTangents(),
                         .mirrored = draw.mirrored,
                         .jointCount = draw.jointCount,
                         .morphTargets = draw.morphTargets,
                         .vertexCount = draw.gpu->vertexCount(),
                         .itemBase = draw.itemBase});
        draw.gpu->draw();
        throttle.drew(draw.gpu->primitiveCount());
        counts.drawCalls += 1;
        counts.triangles += draw.gpu->triangleCount();
    }

    // Leave the state the built-in pass and other GL users of the context expect.
    gl_.Disable(GL_BLEND);
    gl_.DepthMask(GL_TRUE);
    gl_.FrontFace(GL_CCW);
    for (GLint unit = 0; unit <= kMorphUnit; ++unit) {
        gl_.ActiveTexture(GLenum(GL_TEXTURE0 + unit));
        gl_.BindTexture(unit < kTextureSlots ? GL_TEXTURE_2D : GL_TEXTURE_BUFFER, 0);
        if (unit < kTextureSlots)
            gl_.BindSampler(GLuint(unit), 0);
    }
    gl_.ActiveTexture(GL_TEXTURE0);
    gl_.BindVertexArray(0);
    gl_.UseProgram(0);
    return counts;
}

}  // namespace sg::render
