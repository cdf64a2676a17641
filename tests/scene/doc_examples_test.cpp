// The examples of docs/transform-hierarchy.md, run as written, with what the page says they give.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "scene/scene_reference.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {
namespace {

using namespace sg::literals;
using test::near;

TEST(DocExamples, BuildingAHierarchy) {
    sg::TransformTree tree;
    sg::Transform car = tree.create("SimpleCar");
    sg::Transform body = tree.create("Body", car);
    body.setLocalScale({3, 1, 2});
    sg::Transform wheel = tree.create("Wheel1", car);
    wheel.setLocalPosition({-1, -0.5f, -1});
    wheel.setLocalEulerAngles(sg::unityEuler(glm::vec3(0, 90, 90)));
    wheel.setLocalScale({1, 0.5f, 1});

    EXPECT_EQ(car.childCount(), 2u);
    EXPECT_EQ(car.child(1), wheel);
    EXPECT_EQ(wheel.parent(), car);
    EXPECT_EQ(wheel.root(), car);
    EXPECT_TRUE(wheel.isChildOf(car));
    EXPECT_TRUE(wheel.isChildOf(wheel));
    EXPECT_EQ(tree.find("SimpleCar/Wheel1"), wheel);
    EXPECT_EQ(car.find("Wheel1"), wheel);
    EXPECT_EQ(wheel.path(), "SimpleCar/Wheel1");
    wheel.setAsFirstSibling();
    std::vector<std::string> children, order;
    for (sg::Transform child : car.children())
        children.push_back(child.name());
    for (sg::Transform t : tree.hierarchyOrder())
        order.push_back(t.name());
    EXPECT_EQ(children, (std::vector<std::string>{"Wheel1", "Body"}));
    EXPECT_EQ(order, (std::vector<std::string>{"SimpleCar", "Wheel1", "Body"}));
}

TEST(DocExamples, SetParentAndWorldPositionStays) {
    sg::TransformTree tree;
    sg::Transform sun = tree.create("Sun");
    sg::Transform earth = tree.create("Earth");
    earth.setLocalPosition({6, 0, 0});
    sun.setLocalScale({2, 2, 2});

    earth.setParent(sun);
    EXPECT_TRUE(near(earth.position(), glm::dvec3(6, 0, 0)));
    EXPECT_TRUE(near(earth.localPosition(), glm::dvec3(3, 0, 0)));
    earth.setParent({}, false);
    EXPECT_TRUE(near(earth.position(), glm::dvec3(3, 0, 0)));
    earth.setParent(sun, false);
    EXPECT_TRUE(near(earth.position(), glm::dvec3(6, 0, 0)));
    EXPECT_EQ(test::errorMessage([&] { sun.setParent(earth); }, ErrorCode::HierarchyCycle),
              "Transform::setParent(): would create a cycle: 'Sun' is an ancestor of 'Earth'");
}

TEST(DocExamples, Moving) {
    sg::TransformTree tree;
    sg::Transform cube = tree.create("Cube");
    sg::Transform camera = tree.create("Camera");
    sg::Transform target = tree.create("Target");
    camera.setLocalPosition({0, 0, 10});
    camera.setLocalRotation(glm::angleAxis(glm::pi<float>(), glm::vec3(0, 1, 0)));  // looks at -Z
    target.setLocalPosition({5, 0, 0});
    const float dt = 0.5f;

    cube.translate(glm::vec3(0, 0, 10) * dt);
    EXPECT_TRUE(near(cube.position(), glm::dvec3(0, 0, 5)));
    cube.translate({1, 0, 0}, sg::Space::World);
    EXPECT_TRUE(near(cube.position(), glm::dvec3(1, 0, 5)));
    cube.translate({1, 0, 0}, camera);  // the camera's right is world -X
    EXPECT_TRUE(near(cube.position(), glm::dvec3(0, 0, 5), 1e-6));
    cube.rotate(glm::vec3(0, 1, 0), 90_deg * dt);
    cube.rotate(sg::unityEuler(glm::vec3(0, 90, 0)), sg::Space::World);
    cube.rotateAround(target.position(), {0, 1, 0}, 10_deg);
    cube.lookAt(camera);
    EXPECT_TRUE(near(cube.forward(),
                     glm::normalize(glm::dvec3(camera.position()) - glm::dvec3(cube.position())),
                     1e-5));
    cube.lookAt({0, 5, 0}, {0, 0, 1});
    EXPECT_TRUE(near(cube.forward(),
                     glm::normalize(glm::dvec3(0, 5, 0) - glm::dvec3(cube.position())), 1e-5));
}

TEST(DocExamples, HandlesAndStaleness) {
    sg::TransformTree tree;
    sg::Transform old = tree.create("Old");
    tree.destroy(old);
    EXPECT_EQ(test::errorMessage([&] { (void)old.position(); }, ErrorCode::StaleHandle),
              "Transform::position(): stale handle (slot 1, generation 1): the node was destroyed");
    sg::Transform fresh = tree.create("Fresh");
    EXPECT_EQ(fresh.handle().index, 1u);
    EXPECT_EQ(fresh.handle().generation, 2u);
    EXPECT_EQ(test::errorMessage(
                  [&] {
                      old.setLocalPosition({5, 5, 5});
                  },
                  ErrorCode::StaleHandle),
              "Transform::setLocalPosition(): stale handle (slot 1, generation 1): the node was "
              "destroyed and its slot reused by 'Fresh'");
}

TEST(DocExamples, HandlesAcrossMoves) {
    sg::TransformTree tree;
    sg::Transform wheel = tree.create("Wheel");
    tree = sg::TransformTree();
    sg::Transform camera = tree.create("Camera");
    EXPECT_EQ(camera.handle(), (TransformHandle{1, 2}));
    EXPECT_EQ(test::errorMessage([&] { (void)wheel.name(); }, ErrorCode::StaleHandle),
              "Transform::name(): stale handle (slot 1, generation 1): the node is gone: its "
              "TransformTree was moved from or assigned to");
}

TEST(DocExamples, WorldMatricesCanOverflow) {
    sg::TransformTree tree;
    sg::Transform parent = tree.create("P");
    sg::Transform child = tree.create("C", parent);
    const glm::quat turn45 = sg::quatXYZW(0.0f, 0.0f, 0.38268343f, 0.92387953f);
    parent.setLocalScale({1e38f, 1e38f, 1e38f});
    parent.setLocalRotation(turn45);
    child.setLocalScale({10, 10, 10});
    child.setLocalRotation(turn45);
    const glm::mat4 world = child.localToWorldMatrix();
    EXPECT_TRUE(std::isnan(world[0][0]));
    EXPECT_TRUE(std::isinf(world[0][1]));
    EXPECT_EQ(world[0][2], 0.0f);
    EXPECT_EQ(tree.firstNonFiniteWorld(), child);
    EXPECT_EQ(test::errorMessage([&] { (void)child.worldToLocalMatrix(); }, ErrorCode::NonFinite),
              "Transform::worldToLocalMatrix(): the world matrix of 'C' is not finite (the chain "
              "above it overflows)");
}

TEST(DocExamples, ManyEditsAtOnce) {
    sg::TransformTree tree;
    sg::Transform arm = tree.create("Arm");
    sg::Transform hand = tree.create("Hand", arm);
    const std::vector<sg::TransformTree::LocalPose> poses = {
        {arm.handle(),
         {1, 0, 0},
         sg::quatXYZW(0.0f, 0.70710678f, 0.0f, 0.70710678f)},  // 90 deg about +Y
        {hand.handle(), {0, 0, 2}, sg::quatXYZW(0.0f, 0.0f, 0.0f, 1.0f)},
    };
    tree.setLocalPoses(poses);
    tree.update();
    EXPECT_TRUE(near(hand.position(), glm::dvec3(3, 0, 0)));
}

}  // namespace
}  // namespace sg
