// Frames of many lights: the shaders hold 256 (render/light_uniforms.hpp), so a glTF scene of a
// dozen or a hundred lamps renders with every one of them, on built-in shapes and glTF items
// alike. (Until the lights moved to a uniform block the shaders held 9, and such a frame was
// refused.)
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "headless.hpp"
#include "pbr_scenes.hpp"

namespace {

using sg::render::DrawItem;
using sg::render::MeshDrawItem;
using sg::render::PunctualLight;

constexpr int kColumns = 5, kRows = 4;  // 20 lights

// The centre of grid cell (column, row) in the orthographic view's square of side 2.
glm::vec3 cellCentre(int column, int row) {
    return {-1.0f + 0.4f * (float(column) + 0.5f), -1.0f + 0.5f * (float(row) + 0.5f), 0.0f};
}

// The pixel of a 64x64 image at that centre (the image's rows run top down).
sg::Rgba8 pixelAt(const sg::Image& image, int column, int row) {
    const glm::vec3 c = cellCentre(column, row);
    return image.pixel(int((c.x + 1.0f) * 32.0f), int((1.0f - c.y) * 32.0f));
}

enum class Items { Builtin, Gltf };

// A white quad in each cell with a white point light 0.1 in front of its centre, whose range
// (0.2) ends well before the next cell (0.4 away): each quad is lit by its own light alone, so
// a light left out leaves its quad black. No key light, no ambient, a black background.
TEST(ManyLights, TwentyPointLightsEachLightTheirOwnQuad) {
    for (const Items kind : {Items::Builtin, Items::Gltf}) {
        SCOPED_TRACE(kind == Items::Builtin ? "built-in quads" : "glTF quads");
        sg::test::Headless h;
        std::vector<DrawItem> builtins;
        std::vector<MeshDrawItem> meshes;
        std::vector<PunctualLight> lights;
        const auto mesh =
            sg::test::meshOf(sg::test::quad(0.15f), sg::test::pbr(glm::vec4(1), 0, 1));
        for (int row = 0; row < kRows; ++row) {
            for (int column = 0; column < kColumns; ++column) {
                const glm::mat4 at = glm::translate(glm::mat4(1), cellCentre(column, row));
                if (kind == Items::Builtin)
                    builtins.push_back({sg::BuiltinMesh::Quad, glm::scale(at, glm::vec3(0.3f)),
                                        glm::vec3(1), false});
                else
                    meshes.push_back(sg::test::itemOf(mesh, at));
                PunctualLight light;
                light.position = cellCentre(column, row) + glm::vec3(0, 0, 0.1f);
                light.intensity = 0.02f;
                light.range = 0.2f;
                lights.push_back(light);
            }
        }
        sg::render::Frame frame = sg::test::orthoFrame(meshes);
        frame.items = builtins;
        frame.clearColor = glm::vec4(0, 0, 0, 1);
        frame.lights = lights;
        const sg::Image image = h.renderer.renderToImage(frame);
        for (int row = 0; row < kRows; ++row) {
            for (int column = 0; column < kColumns; ++column) {
                EXPECT_GT(pixelAt(image, column, row)[0], 150)
                    << "light " << row * kColumns + column << ", column " << column << ", row "
                    << row;
            }
        }
        EXPECT_EQ(image.pixel(0, 0)[0], 0) << "the background is unlit";
    }
}

// The renderer compiles pbr.frag's loop over further lights out of the program it uses for
// frames without them (as for built-in shapes): one renderer given a glTF quad under the key
// light alone and with a red point light as well, in turns, draws each as it should.
TEST(ManyLights, GltfFramesWithAndWithoutFurtherLightsInTurns) {
    sg::test::Headless h;
    const std::vector<MeshDrawItem> items = {sg::test::itemOf(
        sg::test::meshOf(sg::test::quad(), sg::test::pbr(glm::vec4(1), 0.0f, 1.0f)))};
    sg::render::Frame frame = sg::test::orthoFrame(items);
    frame.light = {glm::vec3(0, 0, -1), glm::vec3(0, 1, 0), 2.0f};  // green, head-on
    PunctualLight red;
    red.position = glm::vec3(0, 0, 1);
    red.color = glm::vec3(1, 0, 0);
    red.intensity = 2.0f;
    const std::vector<PunctualLight> lights = {red};
    const sg::Image keyOnly = h.renderer.renderToImage(frame);
    EXPECT_EQ(keyOnly.pixel(32, 32)[0], 0) << "no red light";
    EXPECT_GT(keyOnly.pixel(32, 32)[1], 100) << "the green key light";
    for (int turn = 0; turn < 2; ++turn) {
        SCOPED_TRACE("turn " + std::to_string(turn));
        frame.lights = lights;
        const sg::Image both = h.renderer.renderToImage(frame);
        EXPECT_GT(both.pixel(32, 32)[0], 100) << "the red light";
        EXPECT_EQ(both.pixel(32, 32)[1], keyOnly.pixel(32, 32)[1]) << "the green key light";
        frame.lights = {};
        EXPECT_EQ(h.renderer.renderToImage(frame).pixels, keyOnly.pixels);
    }
}

}  // namespace
