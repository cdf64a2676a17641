// render/mesh_pass.hpp (private): how a frame's MeshDrawItems (glTF primitives) get drawn.
//
// Two steps, so that a bad frame throws before anything is drawn (Renderer::render's promise):
//   prepare()  checks every item, uploads meshes and textures it has not seen (they
//              stay cached, see asset_cache.hpp), packs the frame's joint matrices and morph
//              weights into one buffer texture and orders the draws: opaque items in frame
//              order, then masked ones, then blended ones from far to near (by the view depth of
//              each primitive's bounding-box centre), since blending needs what is behind drawn
//              first and does not write depth;
//   draw()     issues them, one draw call per item, after the built-in shapes.
// Nothing is compiled or allocated until a frame has MeshDrawItems, so scenes of built-in
// shapes pay nothing for this pass.
//
// Pitfall: sorting by centre is per item, not per triangle: two blended items that interpenetrate,
// or one whose own triangles overlap on screen, may still show in the wrong order.
#pragma once

#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "render/asset_cache.hpp"
#include "render/gpu_primitive.hpp"
#include "render/gpu_texture.hpp"
#include "render/pbr_program.hpp"
#include "render/queue_throttle.hpp"
#include "sg/render/frame.hpp"

namespace sg::render {

class MeshPass {
  public:
    explicit MeshPass(const gl::Functions& gl);
    ~MeshPass();
    MeshPass(const MeshPass&) = delete;
    MeshPass& operator=(const MeshPass&) = delete;

    // Throws NonFinite (naming the item), InvalidArgument for a null mesh, a primitive
    // index out of range, joint indices past the joints given, inconsistent mesh data or a bad
    // image, and Unsupported from the GL; then nothing of this frame is drawn.
    void prepare(const Frame& frame);
    // Draws what prepare() set up, with the framebuffer, depth test and sRGB state render() set,
    // and says how much (for Renderer::lastStats()). Each draw counts towards `throttle`'s
    // chunks (a glTF primitive is never split).
    struct Counts {
        int drawCalls = 0;
        long long triangles = 0;
    };
    Counts draw(const Frame& frame, const glm::mat4& viewProjection, const glm::mat4& cameraWorld,
                QueueThrottle& throttle);

    // GPU copies held now, for tests of the cache.
    std::size_t cachedPrimitives() const { return primitives_.size(); }
    std::size_t cachedTextures() const { return textures_.size(); }

  private:
    struct Draw {
        const MeshDrawItem* item = nullptr;
        const GpuPrimitive* gpu = nullptr;
        const Material* material = nullptr;
        std::array<GLuint, kTextureSlots> textures{};
        std::array<GLuint, kTextureSlots> samplers{};
        int itemBase = 0;
        int jointCount = 0;
        int morphTargets = 0;
        bool mirrored = false;  // world * skin has a negative determinant: outside winds clockwise
        float depth = 0.0f;     // view-space z of the centre: more negative is farther
    };

    void prepareItem(const Frame& frame, std::size_t index);
    void ensureResources(const Frame& frame);

    const gl::Functions& gl_;
    // pbr.frag with the loop over further lights, and without it for frames that have none.
    std::unique_ptr<PbrProgram> allLights_, keyLightOnly_;
    std::unique_ptr<SamplerObjects> samplers_;
    std::unique_ptr<GpuTexture> white_;  // 1x1, stands in for missing textures
    AssetCache<MeshData, GpuPrimitive> primitives_;
    AssetCache<Image, GpuTexture> textures_;
    GLuint itemBuffer_ = 0;
    GLuint itemTexture_ = 0;
    std::vector<glm::vec4> itemData_;  // this frame's joints and weights
    std::vector<Draw> draws_;
};

}  // namespace sg::render
