// Draw chunks (render/queue_throttle.hpp): on a software rasterizer render() splits a frame's
// drawing into chunks and waits for the driver between them. That must bound what is queued
// without changing a pixel, and leave hardware drivers alone.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "headless.hpp"
#include "pbr_scenes.hpp"
#include "render/queue_throttle.hpp"
#include "sg/geometry/builtin_mesh.hpp"
#include "support/expect_error.hpp"

namespace {

using sg::render::DrawItem;
using sg::render::MeshDrawItem;
using sg::render::Renderer;
using sg::test::Headless;

TEST(QueueThrottle, KnowsSoftwareRasterizersByName) {
    struct Row {
        const char* glRenderer;
        bool software;
    };
    const Row rows[] = {
        {"llvmpipe (LLVM 15.0.6, 256 bits)", true},
        {"softpipe", true},
        {"Software Rasterizer", true},
        {"zink (llvmpipe (LLVM 15.0.6, 256 bits))", true},
        {"NVIDIA H100 80GB HBM3/PCIe/SSE2", false},
        {"AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6, DRM 3.49, 6.1.0)", false},
        {"Mesa Intel(R) UHD Graphics 620 (KBL GT2)", false},
        {"", false},
    };
    for (const Row& row : rows)
        EXPECT_EQ(sg::render::isSoftwareRasterizer(row.glRenderer), row.software) << row.glRenderer;
}

TEST(QueueThrottle, DefaultChunkFollowsTheDriver) {
    Headless h;
    const long long expected = sg::render::isSoftwareRasterizer(h.renderer.glRenderer())
                                   ? Renderer::kSoftwareDrawChunkTriangles
                                   : 0;
    EXPECT_EQ(h.renderer.drawChunkTriangles(), expected) << h.renderer.glRenderer();
}

TEST(QueueThrottle, RejectsANegativeChunk) {
    Headless h;
    EXPECT_TRUE(sg::test::throwsError([&] { h.renderer.setDrawChunkTriangles(-1); },
                                      sg::ErrorCode::InvalidArgument,
                                      "Renderer::setDrawChunkTriangles(): -1 is negative"));
    EXPECT_EQ(h.renderer.drawChunkTriangles(),
              sg::render::isSoftwareRasterizer(h.renderer.glRenderer())
                  ? Renderer::kSoftwareDrawChunkTriangles
                  : 0)
        << "unchanged";
}

// 100 small spheres in a 10 x 10 grid, in one instanced batch.
std::vector<DrawItem> throttleSphereGrid() {
    std::vector<DrawItem> items;
    for (int i = 0; i < 100; ++i) {
        const glm::vec3 position(float(i % 10) * 0.2f - 0.9f, float(i / 10) * 0.2f - 0.9f, 0.0f);
        const glm::mat4 world =
            glm::scale(glm::translate(glm::mat4(1), position), glm::vec3(0.18f));
        items.push_back(
            {sg::BuiltinMesh::Sphere, world, glm::vec3(0.9f, 0.3f, float(i) / 100), false});
    }
    return items;
}

TEST(QueueThrottle, SplitsInstancedBatchesWithoutChangingAPixel) {
    const long long sphere =
        static_cast<long long>(sg::makeBuiltinMesh(sg::BuiltinMesh::Sphere).indices.size() / 3);
    const std::vector<DrawItem> items = throttleSphereGrid();
    struct Row {
        const char* name;
        long long chunk;
        int drawCalls, queueWaits;
    };
    // A fence closes each full chunk; from the third on, each waits for the one two before it.
    const Row rows[] = {
        {"no chunks", 0, 1, 0},
        {"one chunk for all", 100 * sphere, 1, 0},
        {"ten spheres a chunk", 10 * sphere, 10, 8},
        {"a chunk ends inside a sphere", 10 * sphere - 1, 10, 8},
        {"a chunk smaller than a sphere", 1, 100, 98},
    };
    Headless h;
    h.renderer.setDrawChunkTriangles(0);
    const sg::Image unchunked = h.renderer.renderToImage(sg::test::standardFrame(items));
    for (const Row& row : rows) {
        h.renderer.setDrawChunkTriangles(row.chunk);
        const sg::Image image = h.renderer.renderToImage(sg::test::standardFrame(items));
        EXPECT_EQ(h.renderer.lastStats().drawCalls, row.drawCalls) << row.name;
        EXPECT_EQ(h.renderer.lastStats().queueWaits, row.queueWaits) << row.name;
        EXPECT_EQ(h.renderer.lastStats().triangles, 100 * sphere) << row.name;
        EXPECT_EQ(image.pixels, unchunked.pixels) << row.name;
    }
}

TEST(QueueThrottle, CountsGltfDrawsWithoutChangingAPixel) {
    // Five overlapping quads of two triangles, blended so that the order shows: with chunks of
    // two triangles each quad closes one, and the third to fifth wait.
    std::vector<MeshDrawItem> items;
    for (int i = 0; i < 5; ++i) {
        sg::Material material = sg::test::unlit(glm::vec4(0.2f * float(i), 0.5f, 1.0f, 0.5f));
        material.alphaMode = sg::AlphaMode::Blend;
        items.push_back(sg::test::itemOf(
            sg::test::meshOf(sg::test::quad(0.5f), material),
            glm::translate(glm::mat4(1), glm::vec3(0.1f * float(i), 0, 0.1f * float(i)))));
    }
    Headless h;
    h.renderer.setDrawChunkTriangles(0);
    const sg::Image unchunked = h.renderer.renderToImage(sg::test::orthoFrame(items));
    EXPECT_EQ(h.renderer.lastStats().queueWaits, 0);
    h.renderer.setDrawChunkTriangles(2);
    const sg::Image chunked = h.renderer.renderToImage(sg::test::orthoFrame(items));
    EXPECT_EQ(h.renderer.lastStats().drawCalls, 5);
    EXPECT_EQ(h.renderer.lastStats().queueWaits, 3);
    EXPECT_EQ(chunked.pixels, unchunked.pixels);
}

TEST(QueueThrottle, EachFrameStartsAfresh) {
    // Fences left from one frame must not count in the next: the same frame waits as often.
    const std::vector<DrawItem> items = throttleSphereGrid();
    Headless h;
    h.renderer.setDrawChunkTriangles(1);
    for (int frame = 0; frame < 3; ++frame) {
        h.renderer.render(sg::test::standardFrame(items));
        EXPECT_EQ(h.renderer.lastStats().queueWaits, 98) << "frame " << frame;
    }
}

}  // namespace
