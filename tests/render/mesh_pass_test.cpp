// The glTF pass's GPU caches: one upload per geometry and per image use, and entries dropped
// once the asset is freed (the renderer holds weak references only).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "pbr_scenes.hpp"
#include "render/mesh_pass.hpp"
#include "sg/platform/osmesa/osmesa_context.hpp"

namespace {

using sg::render::MeshDrawItem;
using sg::render::MeshPass;

struct Pass {
    sg::OsMesaContext context;  // first: outlives the GL objects
    sg::gl::Functions gl{&sg::OsMesaContext::getProcAddress};
    MeshPass pass{gl};
    sg::render::QueueThrottle throttle{gl};
};

TEST(MeshPass, UploadsEachPrimitiveAndImageUseOnce) {
    Pass p;
    const std::vector<sg::Rgba8> texel = {{255, 0, 0, 255}};
    const auto image = sg::test::imageOf(1, 1, texel);
    sg::Material material = sg::test::pbr(glm::vec4(1), 0.0f, 1.0f);
    material.baseColorTexture = sg::test::slotOf(image);  // sRGB
    material.emissiveTexture = sg::test::slotOf(image);   // sRGB again: the same texture
    material.occlusionTexture = sg::test::slotOf(image);  // linear: a second one
    const auto mesh = sg::test::meshOf(sg::test::quad(), material);
    const std::vector<MeshDrawItem> items = {sg::test::itemOf(mesh), sg::test::itemOf(mesh)};
    p.pass.prepare(sg::test::orthoFrame(items));
    EXPECT_EQ(p.pass.cachedPrimitives(), 1u);
    EXPECT_EQ(p.pass.cachedTextures(), 2u);
    p.pass.prepare(sg::test::orthoFrame(items));  // the next frame uploads nothing new
    EXPECT_EQ(p.pass.cachedPrimitives(), 1u);
    EXPECT_EQ(p.pass.cachedTextures(), 2u);
}

// Geometry that meshes share (a glTF file's primitives with the same accessors, each mesh of
// another material) is one upload.
TEST(MeshPass, SharedGeometryIsUploadedOnce) {
    Pass p;
    const auto red = sg::test::meshOf(sg::test::quad(), sg::test::unlit(glm::vec4(1, 0, 0, 1)));
    auto green = std::make_shared<sg::Mesh>(*red);
    green->primitives[0].material =
        std::make_shared<const sg::Material>(sg::test::unlit(glm::vec4(0, 1, 0, 1)));
    const std::vector<MeshDrawItem> items = {sg::test::itemOf(red), sg::test::itemOf(green)};
    p.pass.prepare(sg::test::orthoFrame(items));
    EXPECT_EQ(p.pass.cachedPrimitives(), 1u);
}

TEST(MeshPass, DropsTheCopiesOfFreedAssets) {
    Pass p;
    {
        sg::Material material = sg::test::unlit(glm::vec4(1));
        const std::vector<sg::Rgba8> texel = {{1, 2, 3, 4}};
        material.baseColorTexture = sg::test::slotOf(sg::test::imageOf(1, 1, texel));
        const std::vector<MeshDrawItem> items = {
            sg::test::itemOf(sg::test::meshOf(sg::test::quad(), material))};
        p.pass.prepare(sg::test::orthoFrame(items));
        EXPECT_EQ(p.pass.cachedPrimitives(), 1u);
        EXPECT_EQ(p.pass.cachedTextures(), 1u);
    }  // the mesh, its material and the image are freed here
    p.pass.prepare(sg::test::orthoFrame({}));
    EXPECT_EQ(p.pass.cachedPrimitives(), 0u);
    EXPECT_EQ(p.pass.cachedTextures(), 0u);
}

TEST(MeshPass, ScenesWithoutMeshItemsCompileNothing) {
    // Nothing to check directly but that it works without a program: prepare() and draw() on
    // an empty frame must not touch the (unbuilt) PBR program.
    Pass p;
    const sg::render::Frame frame = sg::test::orthoFrame({});
    p.pass.prepare(frame);
    const MeshPass::Counts counts = p.pass.draw(frame, glm::mat4(1), glm::mat4(1), p.throttle);
    EXPECT_EQ(counts.drawCalls, 0);
    EXPECT_EQ(p.gl.GetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
