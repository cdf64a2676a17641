// Normal maps in the PBR path against OSMesa, on the orthographic view of pbr_scenes.hpp (see
// pbr_renderer_test.cpp): front and back faces, mirrored and skinned items, with and without
// TANGENT.
#include <gtest/gtest.h>

#include <numbers>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "headless.hpp"
#include "pbr_scenes.hpp"
#include "pixel_checks.hpp"

namespace {

using sg::Material;
using sg::MeshData;
using sg::Rgba8;
using sg::render::MeshDrawItem;
using sg::test::expectPixel;
using sg::test::Headless;
using sg::test::itemOf;
using sg::test::meshOf;
using sg::test::orthoFrame;
using sg::test::quad;

constexpr float kPi = std::numbers::pi_v<float>;

// Normal maps against the maths. A texel m (tangent space) stands for the normal
//   m.x T + m.y B + m.z N   in the mesh's own space, B = cross(N, T) * w,
// carried into the world by world * skin (inverse-transpose) and negated on the back of a
// double-sided sheet (docs/rendering.md: the whole frame turns over). Here T = +X (TANGENT, or
// the way u grows, which the derivative path finds), B = +Y (glTF's green points up the image)
// and N = +Z. The mapped quad must shade as a plain quad whose vertex normals are that world
// normal, under a light from the side, 0.5 along +X and 0.3 along +Y from that normal: there
// n.l is about 0.93 for the tilted texels, while a frame turned the wrong way along T or B, the
// faults this table was written for, gives 0.4 or less.
struct NormalMapPose {
    const char* name;
    glm::mat4 world;
    std::vector<glm::mat4> joints;  // empty: not skinned; else every vertex follows joint 0
};

std::vector<NormalMapPose> normalMapPoses() {
    const glm::mat4 id(1.0f);
    const glm::mat4 turned = glm::rotate(id, kPi, glm::vec3(0, 1, 0));  // the back toward us
    const glm::mat4 mirrorX = glm::scale(id, glm::vec3(-1, 1, 1));
    const glm::mat4 mirrorY = glm::scale(id, glm::vec3(1, -1, 1));
    return {
        {"front", id, {}},
        {"back", turned, {}},
        {"mirrored in x", mirrorX, {}},
        {"mirrored in y", mirrorY, {}},
        {"mirrored, back", turned * mirrorX, {}},
        {"skin mirrors", id, {mirrorY}},
        {"world and skin mirror", mirrorX, {mirrorY}},
        {"skin mirrors, back", id, {turned * mirrorX}},
    };
}

// The visible side's world normal for tangent-space `m` (see above).
glm::vec3 expectedNormal(const NormalMapPose& pose, const glm::vec3& m) {
    glm::mat3 linear(pose.world);
    if (!pose.joints.empty())
        linear = linear * glm::mat3(pose.joints[0]);
    const glm::mat3 normals = glm::transpose(glm::inverse(linear));
    const glm::vec3 local =
        m.x * glm::vec3(1, 0, 0) + m.y * glm::vec3(0, 1, 0) + m.z * glm::vec3(0, 0, 1);
    const glm::vec3 n = glm::normalize(normals * local);
    const bool back = (normals * glm::vec3(0, 0, 1)).z < 0.0f;  // the camera is on +Z
    return back ? -n : n;
}

// Renders a normal-mapped quad with texel `texel` (standing for `m`) in every pose, with and
// without TANGENT, against the plain quad of the expected normal.
void expectNormalMapShading(const Rgba8& texel, const glm::vec3& m) {
    Material material = sg::test::pbr(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.0f, 1.0f);
    material.doubleSided = true;
    const std::vector<Rgba8> texels = {texel};
    material.normalTexture = sg::test::slotOf(sg::test::imageOf(1, 1, texels));
    const Material plain = sg::test::pbr(glm::vec4(0.5f, 0.5f, 0.5f, 1.0f), 0.0f, 1.0f);
    Headless h;
    for (const NormalMapPose& pose : normalMapPoses()) {
        const glm::vec3 n = expectedNormal(pose, m);
        MeshData reference = quad();
        reference.normals.assign(4, n);
        const std::vector<MeshDrawItem> referenceItems = {itemOf(meshOf(reference, plain))};
        sg::render::Frame frame = orthoFrame(referenceItems);
        frame.light = {-glm::normalize(n + glm::vec3(0.5f, 0.3f, 0.0f)), glm::vec3(1.0f), kPi};
        const Rgba8 expected = h.renderer.renderToImage(frame).pixel(32, 32);
        for (const bool tangents : {true, false}) {
            SCOPED_TRACE(std::string(pose.name) + (tangents ? ", TANGENT" : ", no TANGENT"));
            MeshData mesh = quad();
            if (tangents)
                mesh.tangents.assign(4, glm::vec4(1, 0, 0, 1));
            if (!pose.joints.empty()) {
                mesh.joints.assign(4, {0, 0, 0, 0});
                mesh.weights.assign(4, glm::vec4(1, 0, 0, 0));
            }
            std::vector<MeshDrawItem> items = {itemOf(meshOf(mesh, material), pose.world)};
            items[0].joints = pose.joints;
            frame.meshItems = items;
            // 2 levels: the texel's 8-bit steps put the mapped normal within about 0.3 degrees
            // of the exact one (n.l off by 1e-4 and less), plus the sRGB rounding of each image.
            expectPixel(h.renderer.renderToImage(frame), 32, 32, expected, 2, "mapped normal");
        }
    }
}

TEST(PbrRenderer, FlatNormalMapLeavesTheLightingAlone) {
    // (128, 128, 255) is (0, 0, 1) in tangent space, give or take 1/255: the geometric normal
    // of the visible side in every pose, lit from the side.
    expectNormalMapShading({128, 128, 255, 255}, {0.0f, 0.0f, 1.0f});
}

TEST(PbrRenderer, TiltedNormalMapTurnsTheSurfaceAsItsTangentFrameSays) {
    // (0.6, 0, 0.8) tilts along the tangent, (0, 0.6, 0.8) along the bitangent: texel bytes
    // m * 127.5 + 127.5. The backs and the mirrors are where the tangent frame goes wrong.
    const struct {
        const char* name;
        Rgba8 texel;
        glm::vec3 m;
    } tilts[] = {{"along T", {204, 128, 230, 255}, {0.6f, 0.0f, 0.8f}},
                 {"along B", {128, 204, 230, 255}, {0.0f, 0.6f, 0.8f}}};
    for (const auto& tilt : tilts) {
        SCOPED_TRACE(tilt.name);
        expectNormalMapShading(tilt.texel, tilt.m);
    }
}

}  // namespace
