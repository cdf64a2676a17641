// The PBR path (MeshDrawItems) against OSMesa: each check is a pixel whose value follows from
// the maths (a texel at a pixel centre, a BRDF at normal incidence, a blend of known alphas).
// The view is pbr_scenes.hpp's orthographic one: on these 64 x 64 images pixel (x, y) shows
// world (-1 + (x + 0.5) / 32, 1 - (y + 0.5) / 32) and the unit quad fills the picture.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "headless.hpp"
#include "pbr_scenes.hpp"
#include "pixel_checks.hpp"
#include "support/expect_error.hpp"

namespace {

using sg::AlphaMode;
using sg::ErrorCode;
using sg::Material;
using sg::MeshData;
using sg::Rgba8;
using sg::Sampler;
using sg::TextureFilter;
using sg::TextureTransform;
using sg::TextureWrap;
using sg::render::MeshDrawItem;
using sg::render::PunctualLight;
using sg::test::expectPixel;
using sg::test::Headless;
using sg::test::itemOf;
using sg::test::meshOf;
using sg::test::orthoFrame;
using sg::test::quad;
using sg::test::srgbByte;
using sg::test::throwsError;

constexpr float kPi = std::numbers::pi_v<float>;

std::uint8_t byteOf(float linear) {
    return std::uint8_t(srgbByte(linear));
}

Rgba8 linearBytes(float r, float g, float b, std::uint8_t a = 255) {
    return {byteOf(r), byteOf(g), byteOf(b), a};
}

const Rgba8 kClear = linearBytes(0.1f, 0.2f, 0.4f);

sg::Image renderItems(Headless& h, const std::vector<MeshDrawItem>& items) {
    return h.renderer.renderToImage(orthoFrame(items));
}

// --- Textures -------------------------------------------------------------------------------

TEST(PbrRenderer, UnlitTexelsLandWhereTheirUvsSay) {
    // 4 x 4 texels over 64 x 64 pixels: texel (i, j) covers pixels 16i..16i+15, 16j..16j+15,
    // and image row 0 (the top) sits at UV v = 0, the top of the quad.
    std::vector<Rgba8> texels;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i)
            texels.push_back({std::uint8_t(40 + 60 * i), std::uint8_t(30 + 70 * j), 200, 255});
    }
    Material material = sg::test::unlit(glm::vec4(1));
    material.baseColorTexture =
        sg::test::slotOf(sg::test::imageOf(4, 4, texels), sg::test::kNearestClamp);
    Headless h;
    const sg::Image image = renderItems(h, {itemOf(meshOf(quad(), material))});
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            // sRGB texel -> linear -> sRGB framebuffer gives the byte back, give or take one.
            expectPixel(image, 16 * i + 8, 16 * j + 8, texels[std::size_t(j * 4 + i)], 1, "texel");
        }
    }
}

TEST(PbrRenderer, MipmapsAverageInLinearLightAndNearestDoesNot) {
    // A 1-texel black and white checker, 256 texels on 64 pixels: 4 texels a pixel, so the
    // trilinear filter reads mip level 2, where every texel is the linear mean 0.5 (byte 188).
    std::vector<Rgba8> texels(256 * 256);
    for (int y = 0; y < 256; ++y) {
        for (int x = 0; x < 256; ++x) {
            const std::uint8_t v = (x + y) % 2 ? 255 : 0;
            texels[std::size_t(y * 256 + x)] = {v, v, v, 255};
        }
    }
    const auto image = sg::test::imageOf(256, 256, texels);
    Material material = sg::test::unlit(glm::vec4(1));
    material.baseColorTexture = sg::test::slotOf(image);  // glTF's default: trilinear
    Headless h;
    const sg::Image smooth = renderItems(h, {itemOf(meshOf(quad(), material))});
    expectPixel(smooth, 20, 40, {188, 188, 188, 255}, 2, "trilinear");

    material.baseColorTexture = sg::test::slotOf(image, sg::test::kNearestClamp);
    const sg::Image sharp = renderItems(h, {itemOf(meshOf(quad(), material))});
    const Rgba8 p = sharp.pixel(20, 40);
    EXPECT_TRUE(p[0] == 0 || p[0] == 255) << "nearest picks one texel, got " << int(p[0]);
}

TEST(PbrRenderer, WrapModesAndTextureTransformScale) {
    // Texels red | green, UVs scaled to u in 0..2 by KHR_texture_transform: four 16-pixel
    // columns read u = 0.25, 0.75, 1.25, 1.75.
    const std::vector<Rgba8> texels = {{255, 0, 0, 255}, {0, 255, 0, 255}};
    const Rgba8 red{255, 0, 0, 255}, green{0, 255, 0, 255};
    const auto image = sg::test::imageOf(2, 1, texels);
    struct Case {
        TextureWrap wrap;
        Rgba8 columns[4];
    };
    const Case cases[] = {{TextureWrap::Repeat, {red, green, red, green}},
                          {TextureWrap::ClampToEdge, {red, green, green, green}},
                          {TextureWrap::MirroredRepeat, {red, green, green, red}}};
    Headless h;
    for (const Case& c : cases) {
        Material material = sg::test::unlit(glm::vec4(1));
        material.baseColorTexture = sg::test::slotOf(
            image, Sampler{TextureFilter::Nearest, TextureFilter::Nearest, c.wrap, c.wrap});
        material.baseColorTexture.transform.scale = glm::vec2(2.0f, 1.0f);
        const sg::Image out = renderItems(h, {itemOf(meshOf(quad(), material))});
        for (int column = 0; column < 4; ++column)
            expectPixel(out, 16 * column + 8, 32, c.columns[column], 0, "wrap");
    }
}

// KHR_texture_transform rotates the UVs counter-clockwise in UV space, whose v points down: u' =
// cos u + sin v, v' = -sin u + cos v. (The extension's GLSL listing has the transpose; Khronos'
// glTF issue 1563 and its sample model, three.js and Blender follow the prose and the example.)
// Texels: top-left red, top-right green, bottom-left blue, bottom-right white.
Material cornersMaterial(const TextureTransform& transform,
                         const Sampler& sampler = sg::test::kNearestClamp) {
    const Rgba8 red{255, 0, 0, 255}, green{0, 255, 0, 255}, blue{0, 0, 255, 255},
        white{255, 255, 255, 255};
    const std::vector<Rgba8> texels = {red, green, blue, white};
    Material material = sg::test::unlit(glm::vec4(1));
    material.baseColorTexture = sg::test::slotOf(sg::test::imageOf(2, 2, texels), sampler);
    material.baseColorTexture.transform = transform;
    return material;
}

TEST(PbrRenderer, TextureTransformRotatesTheUvsCounterClockwise) {
    // Rotation 90 degrees, offset (0, 1): uv' = (v, 1 - u), the image turned clockwise. The
    // picture's top-left quarter (u, v = 0.25) reads (0.25, 0.75), blue; top-right (0.75, 0.25)
    // -> (0.25, 0.25) red; bottom-left (0.25, 0.75) -> (0.75, 0.75) white; bottom-right green.
    Headless h;
    const Material material = cornersMaterial({.offset = {0.0f, 1.0f}, .rotation = kPi / 2});
    const sg::Image out = renderItems(h, {itemOf(meshOf(quad(), material))});
    expectPixel(out, 16, 16, {0, 0, 255, 255}, 0, "top-left");
    expectPixel(out, 48, 16, {255, 0, 0, 255}, 0, "top-right");
    expectPixel(out, 16, 48, {255, 255, 255, 255}, 0, "bottom-left");
    expectPixel(out, 48, 48, {0, 255, 0, 255}, 0, "bottom-right");
}

TEST(PbrRenderer, TextureTransformShowsTheExtensionsExampleQuadrant) {
    // The extension's own example: offset (0, 1), rotation pi/2, scale 0.5 "uses only the lower
    // left quadrant of the source image": u' in [0, 0.5], v' in [0.5, 1], all blue. (Repeating,
    // so that the transposed rotation, which lands on u' in [-0.5, 0], v' in [1, 1.5], shows
    // the green quadrant instead of clamping to blue.)
    Headless h;
    const Sampler repeat{TextureFilter::Nearest, TextureFilter::Nearest, TextureWrap::Repeat,
                         TextureWrap::Repeat};
    const Material material = cornersMaterial(
        {.offset = {0.0f, 1.0f}, .rotation = kPi / 2, .scale = {0.5f, 0.5f}}, repeat);
    const sg::Image out = renderItems(h, {itemOf(meshOf(quad(), material))});
    for (auto [x, y] : {std::pair{16, 16}, {48, 16}, {16, 48}, {48, 48}})
        expectPixel(out, x, y, {0, 0, 255, 255}, 0, "lower-left quadrant");
}

TEST(PbrRenderer, VertexColoursMultiplyTheBaseColour) {
    MeshData mesh = quad();
    mesh.colors.assign(4, glm::vec4(0.5f, 1.0f, 0.25f, 1.0f));
    const Material material = sg::test::unlit(glm::vec4(1.0f, 0.5f, 1.0f, 1.0f));
    Headless h;
    const sg::Image out = renderItems(h, {itemOf(meshOf(mesh, material))});
    expectPixel(out, 32, 32, linearBytes(0.5f, 0.5f, 0.25f), 1, "colour * factor");
}

// --- Alpha modes -----------------------------------------------------------------------------

TEST(PbrRenderer, MaskCutsBelowTheCutoffAndIsOpaqueAbove) {
    // Alpha 0.4 on the left, 0.6 on the right, cutoff 0.5.
    const std::vector<Rgba8> texels = {{255, 255, 255, 102}, {255, 255, 255, 153}};
    Material material = sg::test::unlit(glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
    material.baseColorTexture =
        sg::test::slotOf(sg::test::imageOf(2, 1, texels), sg::test::kNearestClamp);
    material.alphaMode = AlphaMode::Mask;
    Headless h;
    const sg::Image out = renderItems(h, {itemOf(meshOf(quad(), material))});
    expectPixel(out, 16, 32, kClear, 1, "alpha 0.4 is cut");
    expectPixel(out, 48, 32, {255, 0, 0, 255}, 0, "alpha 0.6 is drawn, opaque");

    material.alphaCutoff = 0.3f;
    const sg::Image lower = renderItems(h, {itemOf(meshOf(quad(), material))});
    expectPixel(lower, 16, 32, {255, 0, 0, 255}, 0, "cutoff 0.3 keeps alpha 0.4");
}

TEST(PbrRenderer, OpaqueIgnoresAlpha) {
    Headless h;
    const sg::Image out = renderItems(
        h, {itemOf(meshOf(quad(), sg::test::unlit(glm::vec4(0.0f, 1.0f, 0.0f, 0.1f))))});
    expectPixel(out, 32, 32, {0, 255, 0, 255}, 0, "opaque");
}

TEST(PbrRenderer, BlendMixesInLinearLightOverWhatIsBehind) {
    Material front = sg::test::unlit(glm::vec4(0.0f, 1.0f, 0.0f, 0.5f));
    front.alphaMode = AlphaMode::Blend;
    // Given front first: blended items are drawn after opaque ones whatever the order.
    const std::vector<MeshDrawItem> items = {
        itemOf(meshOf(quad(), front)),
        itemOf(meshOf(quad(1.0f, -1.0f), sg::test::unlit(glm::vec4(1.0f, 0.0f, 0.0f, 1.0f))))};
    Headless h;
    const sg::Image out = renderItems(h, items);
    // 0.5 green + 0.5 red, in linear light; alpha 0.5 + 1 * (1 - 0.5) = 1.
    expectPixel(out, 32, 32, linearBytes(0.5f, 0.5f, 0.0f), 1, "half green over red");
}

TEST(PbrRenderer, BlendedItemsAreSortedBackToFront) {
    Material blue = sg::test::unlit(glm::vec4(0.0f, 0.0f, 1.0f, 0.5f));
    Material red = sg::test::unlit(glm::vec4(1.0f, 0.0f, 0.0f, 0.5f));
    blue.alphaMode = red.alphaMode = AlphaMode::Blend;
    // Front (blue, z = 0) listed first; drawn back to front the picture is
    // 0.5 blue + 0.5 (0.5 red + 0.5 clear); the other order would make red the stronger.
    const std::vector<MeshDrawItem> items = {itemOf(meshOf(quad(), blue)),
                                             itemOf(meshOf(quad(1.0f, -1.0f), red))};
    Headless h;
    const sg::Image out = renderItems(h, items);
    const glm::vec3 clear(0.1f, 0.2f, 0.4f);
    const glm::vec3 expected =
        0.5f * glm::vec3(0, 0, 1) + 0.25f * glm::vec3(1, 0, 0) + 0.25f * clear;
    const std::uint8_t alpha = std::uint8_t(std::lround(255 * (0.5f + 0.5f * (0.5f + 0.5f))));
    expectPixel(out, 32, 32, linearBytes(expected.r, expected.g, expected.b, alpha), 1,
                "back to front");
}

// --- Culling ---------------------------------------------------------------------------------

TEST(PbrRenderer, SingleSidedBacksAreCulledDoubleSidedOnesDrawn) {
    Material material = sg::test::unlit(glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));
    const glm::mat4 turned = glm::rotate(glm::mat4(1), kPi, glm::vec3(0, 1, 0));  // back to us
    Headless h;
    expectPixel(renderItems(h, {itemOf(meshOf(quad(), material), turned)}), 32, 32, kClear, 1,
                "culled");
    material.doubleSided = true;
    expectPixel(renderItems(h, {itemOf(meshOf(quad(), material), turned)}), 32, 32,
                {255, 255, 0, 255}, 0, "double-sided");
}

// A view that mirrors (a camera under a parent scaled (-1, 1, 1)) flips every item's winding on
// screen: the quad's front must still show and its back still be culled.
TEST(PbrRenderer, AMirroredViewCullsTheBacksStill) {
    const Material material = sg::test::unlit(glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));
    const glm::mat4 turned = glm::rotate(glm::mat4(1), kPi, glm::vec3(0, 1, 0));
    Headless h;
    for (const bool back : {false, true}) {
        const std::vector<MeshDrawItem> items = {
            itemOf(meshOf(quad(), material), back ? turned : glm::mat4(1))};
        sg::render::Frame frame = sg::test::orthoFrame(items);
        frame.view = glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1)) * frame.view;
        const sg::Image image = h.renderer.renderToImage(frame);
        if (back)
            expectPixel(image, 32, 32, kClear, 1, "back, culled");
        else
            expectPixel(image, 32, 32, {255, 255, 0, 255}, 0, "front, drawn");
    }
}

// glTF places a skinned mesh by its joints alone (flattenScene gives it an identity world), so a
// mirror in the joint matrices flips its winding on screen as a mirroring world matrix does. A
// single-sided quad mirrored by its joint used to be culled: its outside taken for its inside.
TEST(PbrRenderer, SkinMirroredByItsJointsKeepsItsOutside) {
    const glm::mat4 mirror = glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1));
    const glm::mat4 turned = glm::rotate(glm::mat4(1), kPi, glm::vec3(0, 1, 0));
    struct Case {
        const char* name;
        glm::mat4 world, joint;
        bool mirroredView;
        bool shown;  // else culled
    };
    const Case cases[] = {
        {"the joint mirrors", glm::mat4(1), mirror, false, true},
        {"joint and world mirror, which cancel", mirror, mirror, false, true},
        {"joint and camera mirror, which cancel", glm::mat4(1), mirror, true, true},
        {"the joint turns the back to us", glm::mat4(1), turned, false, false},
        {"the joint mirrors and turns the back to us", glm::mat4(1), turned * mirror, false, false},
    };
    const Material material = sg::test::unlit(glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));
    MeshData mesh = quad();
    mesh.joints.assign(4, {0, 0, 0, 0});
    mesh.weights.assign(4, glm::vec4(1, 0, 0, 0));
    const auto asset = meshOf(mesh, material);
    Headless h;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const std::vector<glm::mat4> joints = {c.joint};
        std::vector<MeshDrawItem> items = {itemOf(asset, c.world)};
        items[0].joints = joints;
        sg::render::Frame frame = orthoFrame(items);
        if (c.mirroredView)
            frame.view = mirror * frame.view;
        const sg::Image image = h.renderer.renderToImage(frame);
        if (c.shown)
            expectPixel(image, 32, 32, {255, 255, 0, 255}, 0, "the outside, drawn");
        else
            expectPixel(image, 32, 32, kClear, 1, "the inside, culled");
    }
}

// --- Lighting --------------------------------------------------------------------------------
// At normal incidence (n = v = l = +Z) glTF's BRDF is
//   (1 - F) c_diff / pi + F D V,  F = f0, D = 1 / (pi alpha^2), V = 1 / 4,
// so with roughness 1 (alpha 1) and a light of pi lux the radiance is
//   (1 - f0) c_diff + f0 / 4.

TEST(PbrRenderer, DirectionalLightOnADielectricAtNormalIncidence) {
    Headless h;
    const std::vector<MeshDrawItem> items = {
        itemOf(meshOf(quad(), sg::test::pbr(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.0f, 1.0f)))};
    sg::render::Frame frame = orthoFrame(items);
    frame.light = {glm::vec3(0, 0, -1), glm::vec3(1.0f), kPi};
    // c_diff = 0.5, f0 = 0.04: 0.96 * 0.5 + 0.01 = 0.49.
    expectPixel(h.renderer.renderToImage(frame), 32, 32, linearBytes(0.49f, 0.49f, 0.49f), 1,
                "dielectric");
}

// The metal below, seen through an orthographic camera scaled, with the quad, by 1e20: the
// camera's view direction (its world matrix's +Z, 1e20 long) squared past float in the
// normalization and came out zero, which left a metal, all specular, black.
TEST(PbrRenderer, AnOrthographicCameraOfHugeScaleLightsAsAnUnscaledOne) {
    Headless h;
    const float s = 1e20f;
    const glm::mat4 scaled = glm::scale(glm::mat4(1), glm::vec3(s));
    const std::vector<MeshDrawItem> items = {itemOf(
        meshOf(quad(), sg::test::pbr(glm::vec4(1.0f, 0.5f, 0.25f, 1.0f), 1.0f, 1.0f)), scaled)};
    sg::render::Frame frame = orthoFrame(items);
    frame.view = sg::render::viewFromCameraWorld(
        glm::translate(glm::mat4(1), glm::vec3(0, 0, 5 * s)) * scaled);
    frame.light = {glm::vec3(0, 0, -1), glm::vec3(1.0f), kPi};
    expectPixel(h.renderer.renderToImage(frame), 32, 32, linearBytes(0.25f, 0.125f, 0.0625f), 1,
                "metal through a camera of scale 1e20");
}

TEST(PbrRenderer, DirectionalLightOnAMetal) {
    Headless h;
    const std::vector<MeshDrawItem> items = {
        itemOf(meshOf(quad(), sg::test::pbr(glm::vec4(1.0f, 0.5f, 0.25f, 1.0f), 1.0f, 1.0f)))};
    sg::render::Frame frame = orthoFrame(items);
    frame.light = {glm::vec3(0, 0, -1), glm::vec3(1.0f), kPi};
    // A metal has no diffuse part and f0 = its base colour: radiance base / 4.
    expectPixel(h.renderer.renderToImage(frame), 32, 32, linearBytes(0.25f, 0.125f, 0.0625f), 1,
                "metal");
}

TEST(PbrRenderer, MetallicRoughnessTextureScalesTheFactors) {
    // Blue channel metallic 0 (a dielectric after all), green roughness 1: as the dielectric.
    Material material = sg::test::pbr(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 1.0f, 1.0f);
    const std::vector<Rgba8> texel = {{0, 255, 0, 255}};
    material.metallicRoughnessTexture = sg::test::slotOf(sg::test::imageOf(1, 1, texel));
    Headless h;
    const std::vector<MeshDrawItem> items = {itemOf(meshOf(quad(), material))};
    sg::render::Frame frame = orthoFrame(items);
    frame.light = {glm::vec3(0, 0, -1), glm::vec3(1.0f), kPi};
    expectPixel(h.renderer.renderToImage(frame), 32, 32, linearBytes(0.49f, 0.49f, 0.49f), 1,
                "metallic from texture.b");
}

TEST(PbrRenderer, PointLightFallsOffWithTheSquareOfDistance) {
    Headless h;
    const std::vector<MeshDrawItem> items = {
        itemOf(meshOf(quad(), sg::test::pbr(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.0f, 1.0f)))};
    // 2 m away, 4 pi candela: pi lux, as in the directional case (the pixel centre is 1/64 m off
    // the axis, which changes the result by 1e-4).
    std::vector<PunctualLight> lights(1);
    lights[0].type = PunctualLight::Type::Point;
    lights[0].position = glm::vec3(0, 0, 2);
    lights[0].intensity = 4 * kPi;
    sg::render::Frame frame = orthoFrame(items);
    frame.lights = lights;
    expectPixel(h.renderer.renderToImage(frame), 32, 32, linearBytes(0.49f, 0.49f, 0.49f), 1,
                "point light");
    lights[0].range = 1.5f;  // shorter than the distance: nothing arrives
    expectPixel(h.renderer.renderToImage(frame), 32, 32, {0, 0, 0, 255}, 0, "out of range");
}

TEST(PbrRenderer, SpotLightIsFullInsideTheInnerConeAndDarkOutsideTheOuter) {
    Headless h;
    const std::vector<MeshDrawItem> items = {
        itemOf(meshOf(quad(), sg::test::pbr(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.0f, 1.0f)))};
    std::vector<PunctualLight> lights(1);
    lights[0].type = PunctualLight::Type::Spot;
    lights[0].position = glm::vec3(0, 0, 1);
    lights[0].direction = glm::vec3(0, 0, -1);
    lights[0].intensity = kPi;  // 1 m: pi lux on the axis
    lights[0].innerConeAngle = 0.2f;
    lights[0].outerConeAngle = 0.5f;  // tan(0.5) = 0.546 m on the quad
    sg::render::Frame frame = orthoFrame(items);
    frame.lights = lights;
    const sg::Image out = h.renderer.renderToImage(frame);
    expectPixel(out, 32, 32, linearBytes(0.49f, 0.49f, 0.49f), 1, "on the axis");
    // Pixel 58: x = 0.828 m, 39.6 degrees off the axis, beyond the outer 28.6.
    expectPixel(out, 58, 32, {0, 0, 0, 255}, 0, "outside the cone");
}

TEST(PbrRenderer, UniformSkyAndOcclusion) {
    // No lights; a sky of radiance 0.5. White dielectric, roughness 1, facing the view:
    // diffuse c_diff * L = 0.5, specular L (f0 A + B) with Karis's fit at roughness 1, n.v = 1:
    // A = 0.4524, B = -0.0024, so 0.5 * (1 + 0.04 * 0.4524 - 0.0024) = 0.50785.
    Material material = sg::test::pbr(glm::vec4(1.0f), 0.0f, 1.0f);
    Headless h;
    std::vector<MeshDrawItem> items = {itemOf(meshOf(quad(), material))};
    sg::render::Frame frame = orthoFrame(items);
    frame.ambient = glm::vec3(0.5f);
    expectPixel(h.renderer.renderToImage(frame), 32, 32, linearBytes(0.50785f, 0.50785f, 0.50785f),
                1, "sky");
    // An occlusion texel of 64 (linear, r channel) at strength 1 scales the sky by 64/255.
    const std::vector<Rgba8> texel = {{64, 0, 0, 255}};
    material.occlusionTexture = sg::test::slotOf(sg::test::imageOf(1, 1, texel));
    items = {itemOf(meshOf(quad(), material))};
    frame.meshItems = items;
    const float occluded = 0.50785f * 64.0f / 255.0f;
    expectPixel(h.renderer.renderToImage(frame), 32, 32, linearBytes(occluded, occluded, occluded),
                1, "occluded sky");
}

TEST(PbrRenderer, EmissiveTextureIsSrgbAndAddsToTheLight) {
    Material material = sg::test::pbr(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 0.0f, 1.0f);
    material.emissiveFactor = glm::vec3(1.0f, 0.5f, 0.0f);
    const std::vector<Rgba8> texel = {{188, 188, 188, 255}};  // sRGB 188: linear 0.5
    material.emissiveTexture = sg::test::slotOf(sg::test::imageOf(1, 1, texel));
    Headless h;
    const sg::Image out = renderItems(h, {itemOf(meshOf(quad(), material))});
    expectPixel(out, 32, 32, linearBytes(0.5f, 0.25f, 0.0f), 1, "emission");
}

// --- Skinning and morph targets --------------------------------------------------------------

TEST(PbrRenderer, SkinningMovesVerticesWithTheirJoints) {
    // A half-size quad whose top edge follows joint 1, lifted 0.4 m: the top edge goes from
    // y = 0.5 to 0.9. Pixel row 8 (y = 0.734) is covered only when skinned.
    MeshData mesh = quad(0.5f);
    mesh.joints = {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0, 0}};
    mesh.weights.assign(4, glm::vec4(1, 0, 0, 0));
    const auto asset = meshOf(mesh, sg::test::unlit(glm::vec4(1)));
    const std::vector<glm::mat4> joints = {glm::mat4(1),
                                           glm::translate(glm::mat4(1), glm::vec3(0, 0.4f, 0))};
    std::vector<MeshDrawItem> items = {itemOf(asset)};
    Headless h;
    expectPixel(renderItems(h, items), 32, 8, kClear, 1, "bind pose");
    items[0].joints = joints;
    const sg::Image skinned = renderItems(h, items);
    expectPixel(skinned, 32, 8, {255, 255, 255, 255}, 0, "lifted top edge");
    expectPixel(skinned, 32, 54, kClear, 1, "bottom edge stays at y = -0.5");

    items[0].joints = std::span(joints).first(1);  // joint 1 is used but not given
    EXPECT_TRUE(throwsError([&] { renderItems(h, items); }, ErrorCode::InvalidArgument,
                            "Renderer::render(): mesh item 0 ('test', primitive 0) uses joint 1 "
                            "but has 1 joint matrices"));
}

TEST(PbrRenderer, MorphTargetsAddWeightedOffsets) {
    // A triangle whose top vertex target 1 moves 0.8 m up; target 0 moves nothing. Weight 0.5
    // moves it 0.4 m: from y = 0.2 to 0.6. Pixel row 12 (y = 0.61) stays clear, row 16
    // (y = 0.484) becomes covered on the axis.
    MeshData mesh;
    mesh.positions = {{-0.8f, -0.8f, 0}, {0.8f, -0.8f, 0}, {0, 0.2f, 0}};
    mesh.normals.assign(3, glm::vec3(0, 0, 1));
    mesh.indices = {0, 1, 2};
    mesh.morphTargets.resize(2);
    mesh.morphTargets[1].positions = {{0, 0, 0}, {0, 0, 0}, {0, 0.8f, 0}};
    const auto asset = meshOf(mesh, sg::test::unlit(glm::vec4(1)));
    std::vector<MeshDrawItem> items = {itemOf(asset)};
    Headless h;
    expectPixel(renderItems(h, items), 32, 16, kClear, 1, "no weights");
    const std::vector<float> weights = {1.0f, 0.5f};
    items[0].morphWeights = weights;
    const sg::Image out = renderItems(h, items);
    expectPixel(out, 32, 16, {255, 255, 255, 255}, 0, "moved up");
    expectPixel(out, 32, 12, kClear, 1, "not beyond 0.6");
}

// --- Points and lines -----------------------------------------------------------------------

TEST(PbrRenderer, PointsAndLinesAreDrawn) {
    // A point at the centre of pixel (10, 20) and a line along pixel row 40; no normals (zero
    // vectors) show the base colour unlit.
    MeshData points;
    points.mode = sg::PrimitiveMode::Points;
    points.positions = {{-1.0f + 10.5f / 32, 1.0f - 20.5f / 32, 0}};
    points.normals = {glm::vec3(0)};
    MeshData lines;
    lines.mode = sg::PrimitiveMode::Lines;
    lines.positions = {{-0.9f, 1.0f - 40.5f / 32, 0}, {0.9f, 1.0f - 40.5f / 32, 0}};
    lines.normals.assign(2, glm::vec3(0));
    lines.indices = {0, 1};
    const Material white = sg::test::pbr(glm::vec4(1), 0.0f, 1.0f);
    Headless h;
    const sg::Image out =
        renderItems(h, {itemOf(meshOf(points, white)), itemOf(meshOf(lines, white))});
    expectPixel(out, 10, 20, {255, 255, 255, 255}, 0, "point");
    expectPixel(out, 12, 20, kClear, 1, "beside the point");
    expectPixel(out, 30, 40, {255, 255, 255, 255}, 0, "line");
    expectPixel(out, 30, 43, kClear, 1, "beside the line");
}

// --- Mixed with built-in shapes and errors ----------------------------------------------------

TEST(PbrRenderer, DepthTestsAgainstBuiltinShapes) {
    // A built-in quad in front (z = 0.5) hides the glTF quad at z = 0 in the middle.
    const std::vector<sg::render::DrawItem> builtins = {
        {sg::BuiltinMesh::Quad, glm::translate(glm::mat4(1), glm::vec3(0, 0, 0.5f)),
         glm::vec3(1, 0, 0), false}};
    const std::vector<MeshDrawItem> items = {
        itemOf(meshOf(quad(), sg::test::unlit(glm::vec4(0, 1, 0, 1))))};
    sg::render::Frame frame = orthoFrame(items);
    frame.items = builtins;
    frame.ambient = glm::vec3(1.0f);  // the built-in quad shows its albedo
    Headless h;
    const sg::Image out = h.renderer.renderToImage(frame);
    expectPixel(out, 32, 32, {255, 0, 0, 255}, 0, "built-in in front");
    expectPixel(out, 2, 2, {0, 255, 0, 255}, 0, "glTF around it");
    EXPECT_EQ(h.renderer.lastStats().drawCalls, 2) << "one instanced batch, one glTF item";
    EXPECT_EQ(h.renderer.lastStats().triangles, 4);
}

TEST(PbrRenderer, RejectsBadItemsBeforeDrawing) {
    Headless h;
    const std::vector<MeshDrawItem> good = {itemOf(meshOf(quad(), sg::test::unlit(glm::vec4(1))))};
    const sg::Image before = renderItems(h, good);

    std::vector<MeshDrawItem> items = good;
    items[0].mesh = nullptr;
    EXPECT_TRUE(throwsError([&] { renderItems(h, items); }, ErrorCode::InvalidArgument,
                            "Renderer::render(): mesh item 0 has no mesh"));
    items = good;
    items[0].primitive = 1;
    EXPECT_TRUE(throwsError(
        [&] { renderItems(h, items); }, ErrorCode::InvalidArgument,
        "Renderer::render(): mesh item 0 ('test', primitive 1): the mesh has 1 primitives"));
    // MeshPrimitive's constructor refuses a null geometry, but the member can still be cleared.
    auto hollow = std::make_shared<sg::Mesh>(*good[0].mesh);
    hollow->primitives[0].geometry = nullptr;
    items = {itemOf(hollow)};
    EXPECT_TRUE(
        throwsError([&] { renderItems(h, items); }, ErrorCode::InvalidArgument,
                    "Renderer::render(): mesh item 0 ('test', primitive 0) has no geometry"));
    items = good;
    items[0].world[3][0] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_TRUE(throwsError([&] { renderItems(h, items); }, ErrorCode::NonFinite,
                            "Renderer::render(): the world matrix of mesh item 0 ('test', "
                            "primitive 0) is NaN or infinite"));
    MeshData broken = quad();
    broken.indices.push_back(9);
    broken.indices.push_back(0);
    broken.indices.push_back(1);
    items = {itemOf(meshOf(broken, sg::test::unlit(glm::vec4(1))))};
    EXPECT_TRUE(throwsError([&] { renderItems(h, items); }, ErrorCode::InvalidArgument,
                            "Renderer::render(): mesh item 0 ('test', primitive 0): indices[6] = 9 "
                            "is not below the vertex count 4"));
    std::vector<PunctualLight> lights(1);
    lights[0].type = PunctualLight::Type::Spot;
    lights[0].direction = glm::vec3(0);
    sg::render::Frame frame = orthoFrame(good);
    frame.lights = lights;
    EXPECT_TRUE(throwsError([&] { h.renderer.render(frame); }, ErrorCode::ZeroVector,
                            "Renderer::render(): the direction of light 0 is zero"));
    EXPECT_TRUE(h.renderer.readPixels().pixels == before.pixels) << "the target is unchanged";
}

TEST(PbrRenderer, SameFrameGivesIdenticalBytes) {
    Material material = sg::test::pbr(glm::vec4(0.8f, 0.3f, 0.2f, 1.0f), 0.3f, 0.4f);
    const std::vector<MeshDrawItem> items = {
        itemOf(meshOf(quad(0.8f), material),
               glm::rotate(glm::mat4(1), 0.6f, glm::normalize(glm::vec3(1, 1, 0))))};
    sg::render::Frame frame = orthoFrame(items);
    frame.light = {glm::vec3(0.3f, -0.4f, -1.0f), glm::vec3(1.0f), 3.0f};
    frame.ambient = glm::vec3(0.1f);
    Headless h;
    const sg::Image first = h.renderer.renderToImage(frame);
    const sg::Image second = h.renderer.renderToImage(frame);
    EXPECT_TRUE(first.pixels == second.pixels);
}

}  // namespace
