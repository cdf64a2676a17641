// Built-in shapes under several lights: every light of the frame (the key light and
// Frame::lights) lights them, as it lights glTF items. They used to see the key light alone, so a
// second light did nothing to a cube and a black key light left the scene dark.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "headless.hpp"
#include "support/expect_error.hpp"

namespace {

using sg::BuiltinMesh;
using sg::ErrorCode;
using sg::render::DrawItem;
using sg::render::PunctualLight;
using sg::test::Headless;
using sg::test::srgbByte;
using sg::test::standardFrame;
using sg::test::throwsError;

PunctualLight directional(const glm::vec3& direction, const glm::vec3& color, float intensity) {
    PunctualLight light;
    light.type = PunctualLight::Type::Directional;
    light.direction = direction;
    light.color = color;
    light.intensity = intensity;
    return light;
}

const std::vector<DrawItem> kWhiteSphere = {
    {BuiltinMesh::Sphere, glm::scale(glm::mat4(1), glm::vec3(2)), glm::vec3(1), false}};

// No ambient light: each side shows only the light that reaches it.
sg::render::Frame sphereUnderTheKeyLightFromPlusX() {
    sg::render::Frame frame = standardFrame(kWhiteSphere);
    frame.ambient = glm::vec3(0.0f);
    frame.light.direction = glm::vec3(-1, 0, 0);
    return frame;
}

PunctualLight redFromMinusX() {
    return directional({1, 0, 0}, {1, 0, 0}, 1.0f);
}

// A white sphere: the key light (white) from +X, a red one from -X. Points on the equator 60
// degrees off the view axis, where neither highlight reaches: n.l = cos 30.
TEST(BuiltinLights, EachSideShowsItsOwnLight) {
    Headless h;
    sg::render::Frame frame = sphereUnderTheKeyLightFromPlusX();
    const std::vector<PunctualLight> lights = {redFromMinusX()};
    frame.lights = lights;
    const sg::Image image = h.renderer.renderToImage(frame);
    // The sphere's silhouette spans about 40 pixels of 64 from z = 3; x = 32 +- 16 lies near
    // 60 degrees round it. Only the shape of the result is asserted: which colour where.
    const sg::Rgba8 right = image.pixel(48, 32), left = image.pixel(16, 32);
    EXPECT_GT(right[0], 150) << "right: the white key light";
    EXPECT_GT(right[1], 150);
    EXPECT_GT(right[2], 150);
    EXPECT_GT(left[0], 150) << "left: the red light";
    EXPECT_EQ(left[1], 0) << "no white light on the left";
    EXPECT_EQ(left[2], 0);
}

// The renderer compiles the loop over further lights out of the program it uses for frames
// without them: one renderer given frames with and without a red light, in turns, draws each as
// it should.
TEST(BuiltinLights, FramesWithAndWithoutFurtherLightsInTurns) {
    Headless h;
    sg::render::Frame frame = sphereUnderTheKeyLightFromPlusX();
    const std::vector<PunctualLight> lights = {redFromMinusX()};
    const sg::Image keyOnly = h.renderer.renderToImage(frame);
    EXPECT_EQ(keyOnly.pixel(16, 32)[0], 0) << "left: no light";
    for (int turn = 0; turn < 2; ++turn) {
        frame.lights = lights;
        EXPECT_GT(h.renderer.renderToImage(frame).pixel(16, 32)[0], 150) << "left: the red light";
        frame.lights = {};
        EXPECT_EQ(h.renderer.renderToImage(frame).pixels, keyOnly.pixels) << "turn " << turn;
    }
}

// A black key light (a scene's first light of intensity 0) leaves the others to light the scene.
TEST(BuiltinLights, ABlackKeyLightLeavesTheOthersOn) {
    Headless h;
    sg::render::Frame frame = sphereUnderTheKeyLightFromPlusX();
    frame.light.intensity = 0.0f;
    const std::vector<PunctualLight> lights = {redFromMinusX()};
    frame.lights = lights;
    const sg::Image image = h.renderer.renderToImage(frame);
    EXPECT_GT(image.pixel(16, 32)[0], 150) << "left: the red light";
    EXPECT_EQ(image.pixel(48, 32)[0], 0) << "right: the black key light adds nothing";
}

// A point light 1 m in front of a white quad, on the view axis, with intensity 0.5: at the
// centre n.l = 1 and the light is I / d^2 = 0.5 (Blinn-Phong takes it as radiance, as for
// directional lights), and the highlight, with n, l and v aligned, adds 0.25 of it.
TEST(BuiltinLights, APointLightFallsOffWithTheSquareOfTheDistance) {
    Headless h;
    const std::vector<DrawItem> quad = {{BuiltinMesh::Quad, glm::mat4(1), glm::vec3(1), false}};
    sg::render::Frame frame = standardFrame(quad);
    frame.ambient = glm::vec3(0.0f);
    frame.light.intensity = 0.0f;
    PunctualLight point;
    point.position = glm::vec3(0, 0, 1);
    point.intensity = 0.5f;
    const std::vector<PunctualLight> lights = {point};
    frame.lights = lights;
    const sg::Image image = h.renderer.renderToImage(frame);
    EXPECT_NEAR(image.pixel(32, 32)[0], srgbByte(0.5f + 0.25f * 0.5f), 2);
}

// The shaders hold 256 lights: the key light and 255 more, or 256 more when the key light is
// black (a scene of point lights only), since a black key light takes no slot. A frame with more
// is refused rather than drawn with some of its lights left out; one that fits is drawn with all
// of them: the last light alone is white, the others black, and the sphere's centre is lit.
TEST(BuiltinLights, TheShadersTake256LightsAndAFrameWithMoreIsRefused) {
    struct Case {
        float keyIntensity;
        std::size_t further;
        const char* error;  // nullptr: drawn
    };
    const Case cases[] = {
        {1.0f, 255, nullptr},
        {1.0f, 256, "Renderer::render(): the frame has 257 lights; the shaders take at most 256"},
        {0.0f, 256, nullptr},
        {0.0f, 257, "Renderer::render(): the frame has 257 lights; the shaders take at most 256"},
    };
    Headless h;
    for (const Case& c : cases) {
        SCOPED_TRACE("key intensity " + std::to_string(c.keyIntensity) + ", " +
                     std::to_string(c.further) + " further lights");
        sg::render::Frame frame = standardFrame(kWhiteSphere);
        frame.ambient = glm::vec3(0.0f);
        frame.light.intensity = c.keyIntensity;
        frame.light.direction = glm::vec3(1, 0, 0);  // grazes the centre: n.l = 0 there
        std::vector<PunctualLight> lights(c.further, directional({0, 0, -1}, {1, 1, 1}, 0.0f));
        lights.back().intensity = 1.0f;  // toward the camera: the centre is lit
        frame.lights = lights;
        if (c.error != nullptr) {
            EXPECT_TRUE(
                throwsError([&] { h.renderer.render(frame); }, ErrorCode::Unsupported, c.error));
            continue;
        }
        const sg::Image image = h.renderer.renderToImage(frame);
        EXPECT_GT(image.pixel(32, 32)[0], 150) << "the last light lights the centre";
    }
}

}  // namespace
