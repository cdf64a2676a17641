// flattenScene for glTF content: mesh assets, skins, morph weights, punctual lights and
// orthographic cameras. No GL needed.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "pbr_scenes.hpp"
#include "sg/math/angle.hpp"
#include "sg/render/scene_frame.hpp"
#include "support/expect_error.hpp"

namespace {

using sg::Scene;
using sg::Transform;
using sg::render::flattenScene;
using sg::render::PunctualLight;
using sg::render::SceneFrame;

void expectNear(const glm::mat4& a, const glm::mat4& b, float eps = 1e-5f) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(a[c][r], b[c][r], eps) << "[" << c << "][" << r << "]";
    }
}

std::shared_ptr<const sg::Mesh> twoPrimitives() {
    auto mesh = std::make_shared<sg::Mesh>();
    mesh->name = "pair";
    mesh->primitives.push_back({sg::test::quad(), nullptr});
    mesh->primitives.push_back({sg::test::quad(0.5f), nullptr});
    mesh->defaultWeights = {0.25f, 0.75f};
    return mesh;
}

TEST(FlattenSceneGltf, OneMeshItemPerPrimitiveWithTheNodesWorldAndWeights) {
    Scene scene;
    Transform node = scene.create("Model");
    node.setLocalPosition({1, 2, 3});
    sg::MeshComponent component;
    component.asset = twoPrimitives();
    scene.meshes().set(node.handle(), component);
    Transform builtin = scene.create("Cube");
    scene.meshes().set(builtin.handle(), {});

    const SceneFrame out = flattenScene(scene, {});
    EXPECT_EQ(out.items.size(), 1u) << "the built-in cube stays a DrawItem";
    ASSERT_EQ(out.meshItems.size(), 2u);
    ASSERT_EQ(out.frame.meshItems.size(), 2u);
    for (std::uint32_t p = 0; p < 2; ++p) {
        const auto& item = out.frame.meshItems[p];
        EXPECT_EQ(item.mesh, component.asset);
        EXPECT_EQ(item.primitive, p);
        expectNear(item.world, glm::translate(glm::mat4(1), {1, 2, 3}));
        EXPECT_TRUE(item.joints.empty());
        ASSERT_EQ(item.morphWeights.size(), 2u) << "the mesh's default weights";
        EXPECT_EQ(item.morphWeights[1], 0.75f);
    }

    scene.meshes().find(node.handle())->morphWeights = {1.0f};
    const SceneFrame animated = flattenScene(scene, {});
    ASSERT_EQ(animated.meshItems[0].morphWeights.size(), 1u) << "the node's own weights win";
    EXPECT_EQ(animated.meshItems[0].morphWeights[0], 1.0f);
}

TEST(FlattenSceneGltf, SkinnedItemsGetWorldSpaceJointsAndAnIdentityWorld) {
    Scene scene;
    Transform root = scene.create("Armature");
    root.setLocalPosition({0, 1, 0});
    Transform bone0 = scene.create("Bone0", root);
    Transform bone1 = scene.create("Bone1", bone0);
    bone1.setLocalPosition({0, 2, 0});
    Transform skinned = scene.create("Skinned", root);
    skinned.setLocalPosition({5, 5, 5});  // ignored, as glTF says
    sg::MeshComponent component;
    component.asset = twoPrimitives();
    scene.meshes().set(skinned.handle(), component);
    const glm::mat4 inverseBind1 = glm::translate(glm::mat4(1), {0, -2, 0});
    scene.skins().set(skinned.handle(),
                      {{bone0.handle(), bone1.handle()}, {glm::mat4(1), inverseBind1}});

    const SceneFrame out = flattenScene(scene, {});
    ASSERT_EQ(out.meshItems.size(), 2u);
    const auto& item = out.meshItems[0];
    expectNear(item.world, glm::mat4(1));
    ASSERT_EQ(item.joints.size(), 2u);
    expectNear(item.joints[0], glm::translate(glm::mat4(1), {0, 1, 0}));
    // Bone1's world (0, 3, 0) times its inverse bind (0, -2, 0).
    expectNear(item.joints[1], glm::translate(glm::mat4(1), {0, 1, 0}));
    EXPECT_EQ(out.meshItems[1].joints.data(), item.joints.data()) << "shared by the primitives";

    scene.transforms().destroy(bone1);
    EXPECT_TRUE(sg::test::throwsError(
        [&] { flattenScene(scene, {}); }, sg::ErrorCode::StaleHandle,
        "flattenScene(): joint 1 of the skin on 'Armature/Skinned' is no longer in the scene"));
}

TEST(FlattenSceneGltf, PunctualLightsFollowTheirNodesAndTurnTheDefaultLightOff) {
    Scene scene;
    Transform lamp = scene.create("Lamp");
    lamp.setLocalPosition({1, 2, 3});
    sg::PunctualLightComponent spot;
    spot.type = sg::PunctualLightComponent::Type::Spot;
    spot.color = {1, 0.5f, 0};
    spot.intensity = 40;
    spot.range = 9;
    spot.innerConeAngle = 0.1f;
    spot.outerConeAngle = 0.3f;
    scene.punctualLights().set(lamp.handle(), spot);

    const SceneFrame out = flattenScene(scene, {});
    EXPECT_EQ(out.frame.light.intensity, 0.0f) << "no default light beside the scene's own";
    ASSERT_EQ(out.frame.lights.size(), 1u);
    const PunctualLight& light = out.frame.lights[0];
    EXPECT_EQ(light.type, PunctualLight::Type::Spot);
    EXPECT_EQ(light.position, glm::vec3(1, 2, 3));
    EXPECT_NEAR(light.direction.z, -1.0f, 1e-6f) << "along the node's -Z";
    EXPECT_EQ(light.color, glm::vec3(1, 0.5f, 0)) << "linear, unconverted";
    EXPECT_EQ(light.intensity, 40.0f);
    EXPECT_EQ(light.range, 9.0f);
    EXPECT_EQ(light.outerConeAngle, 0.3f);

    // A directional light becomes the key light; a second one joins the list.
    Transform sun = scene.create("Sun");
    scene.lights().set(sun.handle(), {});
    Transform moon = scene.create("Moon");
    scene.lights().set(moon.handle(), {glm::vec3(0.5f), 0.25f});
    const SceneFrame lit = flattenScene(scene, {});
    EXPECT_EQ(lit.frame.light.intensity, 1.0f);
    ASSERT_EQ(lit.frame.lights.size(), 2u);
    EXPECT_EQ(lit.frame.lights[0].type, PunctualLight::Type::Directional);
    EXPECT_EQ(lit.frame.lights[0].intensity, 0.25f);
    EXPECT_EQ(lit.frame.lights[1].type, PunctualLight::Type::Spot);
}

TEST(FlattenSceneGltf, OrthographicCamerasUseTheImageAspect) {
    Scene scene;
    Transform node = scene.create("Ortho");
    sg::CameraComponent camera;
    camera.projection = sg::CameraComponent::Projection::Orthographic;
    camera.orthoHalfHeight = 2.0f;
    camera.aspect = 1.0f;  // glTF's aspectRatio: the image's wins
    camera.nearPlane = 0.5f;
    camera.farPlane = 50.0f;
    scene.cameras().set(node.handle(), camera);
    const SceneFrame out = flattenScene(scene, {"", 300, 100});
    expectNear(out.frame.projection, glm::ortho(-6.0f, 6.0f, -2.0f, 2.0f, 0.5f, 50.0f));

    scene.cameras().find(node.handle())->orthoHalfHeight = 0.0f;
    EXPECT_TRUE(sg::test::throwsError(
        [&] { flattenScene(scene, {}); }, sg::ErrorCode::InvalidArgument,
        "flattenScene(): camera 'Ortho': orthographic(): half height 0 is not positive"));
}

TEST(FlattenSceneGltf, FramingCameraSeesAssetBounds) {
    Scene scene;
    Transform node = scene.create("Big");
    auto mesh = std::make_shared<sg::Mesh>();
    mesh->primitives.push_back({sg::test::quad(10.0f), nullptr});
    sg::MeshComponent component;
    component.asset = mesh;
    scene.meshes().set(node.handle(), component);
    const sg::render::BoundingSphere bounds = sg::render::meshBounds(scene);
    EXPECT_NEAR(bounds.radius, 10.0f * std::sqrt(2.0f), 1e-4f);
}

// A morph target moves the box as it moves the vertices the renderer draws: by the node's own
// weights, else the asset's defaults; a zero weight leaves it where it was.
TEST(FlattenSceneGltf, AnAssetsBoundsFollowItsMorphWeights) {
    auto mesh = std::make_shared<sg::Mesh>();
    sg::MeshData geometry = sg::test::quad(1.0f);
    geometry.morphTargets.push_back({std::vector<glm::vec3>(4, glm::vec3(0, 0, 2)), {}, {}});
    geometry.morphTargets.push_back({std::vector<glm::vec3>(4, glm::vec3(3, 0, 0)), {}, {}});
    mesh->primitives.push_back({geometry, nullptr});
    mesh->defaultWeights = {0.5f, 0.0f};
    sg::MeshComponent component;
    component.asset = mesh;
    const struct {
        std::vector<float> weights;
        glm::vec3 min, max;
    } rows[] = {
        {{}, {-1, -1, 1}, {1, 1, 1}},           // the defaults: half of target 0
        {{0.0f, 1.0f}, {2, -1, 0}, {4, 1, 0}},  // the node's own: all of target 1
        {{0.0f, 0.0f}, {-1, -1, 0}, {1, 1, 0}},
    };
    for (const auto& row : rows) {
        component.morphWeights = row.weights;
        const sg::Bounds box = sg::localBounds(component);
        EXPECT_EQ(box.min, row.min) << row.weights.size();
        EXPECT_EQ(box.max, row.max) << row.weights.size();
    }
}

// An asset's box is the union of its primitives' (bind pose); one without vertices has none and
// adds nothing to the scene's sphere (it used to add its node's origin).
TEST(FlattenSceneGltf, AnAssetsBoundsJoinItsPrimitives) {
    auto mesh = std::make_shared<sg::Mesh>();
    mesh->primitives.push_back({sg::test::quad(1.0f), nullptr});
    mesh->primitives.push_back({sg::test::quad(0.5f, 3.0f), nullptr});
    sg::MeshComponent component;
    component.asset = mesh;
    const sg::Bounds box = sg::localBounds(component);
    EXPECT_EQ(box.min, glm::vec3(-1, -1, 0));
    EXPECT_EQ(box.max, glm::vec3(1, 1, 3));

    Scene scene;
    Transform shown = scene.create("Shown");
    shown.setLocalPosition({4, 0, 0});
    scene.meshes().set(shown.handle(), component);
    Transform hollow = scene.create("Hollow");
    hollow.setLocalPosition({-100, 0, 0});
    sg::MeshComponent nothing;
    nothing.asset = std::make_shared<sg::Mesh>();
    EXPECT_TRUE(sg::localBounds(nothing).empty());
    scene.meshes().set(hollow.handle(), nothing);
    const sg::render::BoundingSphere bounds = sg::render::meshBounds(scene);
    EXPECT_NEAR(bounds.center.x, 4.0f, 1e-5f);
    EXPECT_NEAR(bounds.radius, std::sqrt(1.0f + 1.0f + 1.5f * 1.5f), 1e-5f);
}

// A primitive has geometry unless its member is cleared: the constructor refuses a null one, and
// a cleared one adds nothing to the box (the renderer and the exporter refuse it, naming it).
TEST(FlattenSceneGltf, APrimitiveWithoutGeometryIsRefusedOrAddsNothing) {
    EXPECT_TRUE(sg::test::throwsError(
        [] { sg::MeshPrimitive(std::shared_ptr<const sg::MeshData>(), nullptr); },
        sg::ErrorCode::InvalidArgument, "MeshPrimitive::MeshPrimitive(): geometry is null"));

    auto mesh = std::make_shared<sg::Mesh>();
    mesh->primitives.push_back({sg::test::quad(1.0f), nullptr});
    mesh->primitives.push_back({sg::test::quad(0.5f, 3.0f), nullptr});
    mesh->primitives[0].geometry = nullptr;
    sg::MeshComponent component;
    component.asset = mesh;
    const sg::Bounds box = sg::localBounds(component);
    EXPECT_EQ(box.min, glm::vec3(-0.5f, -0.5f, 3));
    EXPECT_EQ(box.max, glm::vec3(0.5f, 0.5f, 3));
}

// glTF places a skinned mesh by its joints alone, so the framing camera must too: a quad whose
// node sits at x = 100 but whose joints hold it elsewhere used to be framed at x = 100, leaving
// the picture empty. Bind-pose box (-1..1, -1..1, 0) under each case's joints.
TEST(FlattenSceneGltf, SkinnedMeshesAreBoundWhereTheirJointsPlaceThem) {
    struct Case {
        const char* name;
        glm::vec3 joint0, joint1;  // the joints' world positions (identity inverse binds)
        glm::vec3 center;          // of the sphere
        float radius;
    };
    const Case cases[] = {
        {"both joints at the origin", {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, std::sqrt(2.0f)},
        // The boxes placed at x = 0 and x = 4 join to -1..5: centre 2, half sides (3, 1, 0).
        {"one joint moved", {0, 0, 0}, {4, 0, 0}, {2, 0, 0}, std::sqrt(10.0f)},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        Scene scene;
        Transform rig = scene.create("Rig");
        Transform joint0 = scene.create("Joint0", rig);
        joint0.setLocalPosition(c.joint0);
        Transform joint1 = scene.create("Joint1", rig);
        joint1.setLocalPosition(c.joint1);
        Transform skinned = scene.create("Skinned");
        skinned.setLocalPosition({100, 0, 0});  // ignored for a skinned mesh, as glTF says
        auto mesh = std::make_shared<sg::Mesh>();
        mesh->primitives.push_back({sg::test::quad(1.0f), nullptr});
        sg::MeshComponent component;
        component.asset = mesh;
        scene.meshes().set(skinned.handle(), component);
        scene.skins().set(skinned.handle(), {{joint0.handle(), joint1.handle()}, {}});

        for (const sg::render::BoundingSphere& bounds :
             {sg::render::meshBounds(scene), sg::render::meshBounds(scene, skinned)}) {
            // 1e-5: float rounding of sums of unit-sized coordinates.
            EXPECT_NEAR(bounds.center.x, c.center.x, 1e-5f);
            EXPECT_NEAR(bounds.center.y, c.center.y, 1e-5f);
            EXPECT_NEAR(bounds.center.z, c.center.z, 1e-5f);
            EXPECT_NEAR(bounds.radius, c.radius, 1e-5f);
        }
    }
}

}  // namespace
