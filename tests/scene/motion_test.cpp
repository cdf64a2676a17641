// Translate, Rotate, RotateAround, LookAt and the direction setters in each Space, under a
// rotated, non-uniformly scaled parent so that frames and scales really differ; expectations from
// GLM.

#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "scene/scene_reference.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/look_rotation.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {
namespace {

using namespace sg::literals;
using test::near;
using test::sameRotation;
using test::unity;
using test::unityQuat;

// A node under a turned, stretched parent, itself turned and stretched.
struct MotionFixture : ::testing::Test {
    TransformTree tree;
    Transform parent = tree.create("Parent");
    Transform node = tree.create("Node", parent);
    Transform frame = tree.create("Frame");  // a third transform for relativeTo
    glm::dquat parentRotation = unityQuat(20, 50, -10);
    glm::dquat nodeRotation = unityQuat(0, 30, 70);

    void SetUp() override {
        parent.setLocalPosition({1, 2, 3});
        parent.setLocalRotation(test::toFloat(parentRotation));
        parent.setLocalScale({2, 0.5f, 3});
        node.setLocalPosition({0.5f, -1, 2});
        node.setLocalRotation(test::toFloat(nodeRotation));
        node.setLocalScale({4, 4, 0.25f});
        frame.setLocalRotation(test::toFloat(unityQuat(90, 0, 0)));
    }
    glm::dvec3 position() const { return glm::dvec3(node.position()); }
    glm::dquat rotation() const { return parentRotation * nodeRotation; }
};

TEST_F(MotionFixture, TranslateInEachSpace) {
    const glm::vec3 v(1, 2, -3);
    struct Row {
        const char* what;
        std::function<void()> move;
        glm::dvec3 offset;
    };
    const std::vector<Row> rows = {
        {"Self (own axes, scale ignored)", [&] { node.translate(v); }, rotation() * glm::dvec3(v)},
        {"Self explicitly", [&] { node.translate(v, Space::Self); }, rotation() * glm::dvec3(v)},
        {"World", [&] { node.translate(v, Space::World); }, glm::dvec3(v)},
        {"relative to Frame", [&] { node.translate(v, frame); },
         unityQuat(90, 0, 0) * glm::dvec3(v)},
        {"relative to null: world", [&] { node.translate(v, Transform()); }, glm::dvec3(v)},
    };
    for (const Row& row : rows) {
        const glm::dvec3 before = position();
        const glm::quat rotationBefore = node.rotation();
        row.move();
        EXPECT_TRUE(near(node.position(), before + row.offset, 1e-5)) << row.what;
        EXPECT_TRUE(sameRotation(node.rotation(), glm::dquat(rotationBefore))) << row.what;
        EXPECT_TRUE(near(node.localToWorldMatrix(), test::referenceWorld(node))) << row.what;
    }
}

TEST_F(MotionFixture, RotateInEachSpace) {
    const glm::dquat turn = unityQuat(0, 90, 0);
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 1, 0));
    const double angle = glm::radians(40.0);
    const glm::dquat axisTurn = glm::angleAxis(angle, axis);
    struct Row {
        const char* what;
        std::function<void()> move;
        bool self;
        glm::dquat turn;
    };
    const std::vector<Row> rows = {
        {"quaternion, Self", [&] { node.rotate(test::toFloat(turn)); }, true, turn},
        {"quaternion, World", [&] { node.rotate(test::toFloat(turn), Space::World); }, false, turn},
        {"Euler, Self", [&] { node.rotate(unity(0, 90, 0), Space::Self); }, true, turn},
        {"Euler, World", [&] { node.rotate(unity(0, 90, 0), Space::World); }, false, turn},
        // The lecture: Rotate(0, 90, 0) is Rotate(Vector3.up, 90).
        {"up by 90 degrees, Self", [&] { node.rotate(glm::vec3(0, 1, 0), glm::radians(90.0f)); },
         true, turn},
        {"axis-angle, Self", [&] { node.rotate(glm::vec3(2, 2, 0), float(angle)); }, true,
         axisTurn},
        {"axis-angle, World", [&] { node.rotate(glm::vec3(1, 1, 0), float(angle), Space::World); },
         false, axisTurn},
    };
    for (const Row& row : rows) {
        const glm::dquat local(node.localRotation());
        const glm::dquat world(node.rotation());
        const glm::dvec3 before = position();
        row.move();
        if (row.self) {
            EXPECT_TRUE(sameRotation(node.localRotation(), local * row.turn)) << row.what;
        } else {
            EXPECT_TRUE(sameRotation(node.rotation(), row.turn * world)) << row.what;
        }
        EXPECT_TRUE(near(node.position(), before, 1e-5)) << row.what;  // turns in place
    }
}

// The lecture's Mover: Rotate(90 * up * dt) then Translate(10 * forward * dt) drives along the
// new heading.
TEST(TransformMotion, MoverDrivesAlongItsHeading) {
    TransformTree tree;
    Transform cube = tree.create("Cube");
    cube.rotate(unity(0, 90, 0));  // face +X
    cube.translate(glm::vec3(0, 0, 10));
    EXPECT_TRUE(near(cube.position(), glm::dvec3(10, 0, 0), 1e-5));
    cube.rotate(glm::vec3(0, 1, 0), 90_deg);  // face -Z
    cube.translate(glm::vec3(0, 0, 1) * 2.0f);
    EXPECT_TRUE(near(cube.position(), glm::dvec3(10, 0, -2), 1e-5));
    EXPECT_TRUE(near(cube.forward(), glm::dvec3(0, 0, -1), 1e-6));
}

TEST_F(MotionFixture, RotateAroundAWorldPoint) {
    const glm::vec3 point(-2, 0, 1);
    const glm::vec3 axis(0, 0, 3);
    const float angle = 75_deg;
    const glm::dquat turn = glm::angleAxis(double(angle), glm::dvec3(0, 0, 1));
    const glm::dvec3 before = position();
    const glm::dquat rotationBefore(node.rotation());
    node.rotateAround(point, axis, angle);
    EXPECT_TRUE(
        near(node.position(), glm::dvec3(point) + turn * (before - glm::dvec3(point)), 1e-5));
    EXPECT_TRUE(sameRotation(node.rotation(), turn * rotationBefore));
    // A full turn in steps comes back (Orbit-style use, 10 degrees a frame).
    for (int i = 0; i < 36; ++i)
        node.rotateAround(point, axis, 10_deg);
    EXPECT_TRUE(
        near(node.position(), glm::dvec3(point) + turn * (before - glm::dvec3(point)), 1e-4));
}

// LookRotation's frame: forward to the target, right = up x forward (normalized), up completes it.
glm::dquat expectedLook(const glm::dvec3& direction, const glm::dvec3& worldUp) {
    const glm::dvec3 f = glm::normalize(direction);
    const glm::dvec3 r = glm::normalize(glm::cross(worldUp, f));
    return glm::quat_cast(glm::dmat3(r, glm::cross(f, r), f));
}

TEST_F(MotionFixture, LookAtTurnsForwardAtTheTarget) {
    struct Row {
        glm::vec3 target, worldUp;
    };
    const std::vector<Row> rows = {
        {{10, 0, 0}, {0, 1, 0}}, {{-3, 7, -2}, {0, 1, 0}},       {{0, 0, -50}, {0, 1, 0}},
        {{4, 4, 4}, {1, 0, 0}},  {{-1, -1, 9}, {0, 0.5f, 0.5f}},
    };
    for (const Row& row : rows) {
        node.lookAt(row.target, row.worldUp);
        const glm::dvec3 direction = glm::dvec3(row.target) - position();
        EXPECT_TRUE(near(node.forward(), glm::normalize(direction), 1e-5));
        EXPECT_TRUE(
            sameRotation(node.rotation(), expectedLook(direction, glm::dvec3(row.worldUp))));
        EXPECT_NEAR(glm::dot(glm::dvec3(node.right()), glm::dvec3(row.worldUp)), 0.0, 1e-5);
    }
}

TEST_F(MotionFixture, LookAtDegenerateCases) {
    // A target at the node's own position: nothing changes.
    const glm::quat before = node.localRotation();
    node.lookAt(node.position());
    EXPECT_EQ(node.localRotation(), before);
    node.lookAt(node);
    EXPECT_EQ(node.localRotation(), before);

    // Straight along worldUp: sg::lookRotation's fallback, the smallest turn from +Z.
    const glm::dvec3 p = position();
    node.lookAt(glm::vec3(p + glm::dvec3(0, 5, 0)));
    EXPECT_TRUE(near(node.forward(), glm::dvec3(0, 1, 0), 1e-5));
    EXPECT_TRUE(sameRotation(node.rotation(),
                             glm::angleAxis(-glm::half_pi<double>(), glm::dvec3(1, 0, 0))));
    node.lookAt(glm::vec3(p - glm::dvec3(0, 5, 0)));
    EXPECT_TRUE(near(node.forward(), glm::dvec3(0, -1, 0), 1e-5));
    EXPECT_TRUE(
        sameRotation(node.rotation(), glm::angleAxis(glm::half_pi<double>(), glm::dvec3(1, 0, 0))));
    // A zero worldUp: the same fallback.
    node.lookAt(glm::vec3(p + glm::dvec3(3, 0, 0)), glm::vec3(0.0f));
    EXPECT_TRUE(near(node.forward(), glm::dvec3(1, 0, 0), 1e-5));
}

TEST_F(MotionFixture, LookAtATransform) {
    frame.setLocalPosition({-4, 2, 8});
    node.lookAt(frame);
    EXPECT_TRUE(near(node.forward(), glm::normalize(glm::dvec3(-4, 2, 8) - position()), 1e-5));
    // A target in another tree is just a point.
    TransformTree other;
    Transform far = other.create("Far");
    far.setLocalPosition({0, 0, -100});
    node.lookAt(far);
    EXPECT_TRUE(near(node.forward(), glm::normalize(glm::dvec3(0, 0, -100) - position()), 1e-5));
}

// Unity's forward/up/right setters set the world rotation outright: the parent's and the node's
// own turns are gone, and only the given axis is pinned (forward also keeps up near world +Y).
TEST_F(MotionFixture, DirectionSettersSetTheWorldRotation) {
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    struct Row {
        const char* what;
        std::function<void(const glm::vec3&)> set;
        glm::vec3 direction;
        glm::dquat expected;  // the world rotation
    };
    const std::vector<Row> rows = {
        {"forward, sideways",
         [&](const glm::vec3& d) { node.setForward(d); },
         {1, 0, 0},
         glm::angleAxis(glm::half_pi<double>(), y)},
        {"forward, any",
         [&](const glm::vec3& d) { node.setForward(d); },
         {-4, 2, 8},
         lookRotation(glm::dvec3(-4, 2, 8))},
        {"forward, tiny",
         [&](const glm::vec3& d) { node.setForward(d); },
         {0, 0, -1e-30f},
         glm::angleAxis(glm::pi<double>(), y)},
        {"forward, straight up: smallest turn from +Z",
         [&](const glm::vec3& d) { node.setForward(d); },
         {0, 5, 0},
         glm::angleAxis(-glm::half_pi<double>(), x)},
        {"up, onto +X",
         [&](const glm::vec3& d) { node.setUp(d); },
         {1, 0, 0},
         glm::angleAxis(-glm::half_pi<double>(), z)},
        {"up, onto +Y: no turn at all",
         [&](const glm::vec3& d) { node.setUp(d); },
         {0, 3, 0},
         glm::dquat(1, 0, 0, 0)},
        {"up, opposite: half a turn",
         [&](const glm::vec3& d) { node.setUp(d); },
         {0, -1, 0},
         fromToRotation(y, -y)},
        {"right, huge",
         [&](const glm::vec3& d) { node.setRight(d); },
         {0, 0, 1e30f},
         glm::angleAxis(-glm::half_pi<double>(), y)},
        {"right, any",
         [&](const glm::vec3& d) { node.setRight(d); },
         {2, -1, 2},
         fromToRotation(x, glm::dvec3(2, -1, 2))},
    };
    for (const Row& row : rows) {
        SetUp();  // the turned node under its turned parent again
        const glm::dvec3 before = position();
        tree.update();
        tree.clearChanged();
        row.set(row.direction);
        // As matrices: q and -q agree, and 1e-6 is some ten float roundings of a unit entry.
        EXPECT_TRUE(near(glm::mat4_cast(node.rotation()), glm::mat4_cast(row.expected), 1e-6))
            << row.what;
        EXPECT_TRUE(near(node.position(), before, 1e-6)) << row.what;
        EXPECT_TRUE(near(node.localToWorldMatrix(), test::referenceWorld(node))) << row.what;
        EXPECT_TRUE(node.hasChanged()) << row.what;
    }
    // The axis set points along the direction.
    node.setForward({-4, 2, 8});
    EXPECT_TRUE(near(node.forward(), glm::normalize(glm::dvec3(-4, 2, 8)), 1e-6));
    EXPECT_NEAR(node.right().y, 0.0f, 1e-6f);  // no roll: right stays level
    node.setUp({1, 1, 0});
    EXPECT_TRUE(near(node.up(), glm::normalize(glm::dvec3(1, 1, 0)), 1e-6));
    node.setRight({0, -2, 0});
    EXPECT_TRUE(near(node.right(), -y, 1e-6));
}

TEST_F(MotionFixture, PointDirectionAndVectorConversions) {
    const glm::dmat4 world = test::referenceWorld(node);
    const glm::dmat4 inverse = glm::inverse(world);
    const glm::dquat rotation = this->rotation();
    const std::vector<glm::vec3> samples = {{0, 0, 0}, {1, 0, 0},  {0, 1, 0},
                                            {0, 0, 1}, {-3, 4, 5}, {0.25f, -8, 2}};
    for (const glm::vec3& s : samples) {
        const glm::dvec3 d(s);
        EXPECT_TRUE(near(node.transformPoint(s), glm::dvec3(world * glm::dvec4(d, 1)), 1e-5));
        EXPECT_TRUE(near(node.transformVector(s), glm::dvec3(world * glm::dvec4(d, 0)), 1e-5));
        EXPECT_TRUE(near(node.transformDirection(s), rotation * d, 1e-5));
        EXPECT_NEAR(glm::length(glm::dvec3(node.transformDirection(s))), glm::length(d), 1e-5);
        EXPECT_TRUE(
            near(node.inverseTransformPoint(s), glm::dvec3(inverse * glm::dvec4(d, 1)), 1e-4));
        EXPECT_TRUE(
            near(node.inverseTransformVector(s), glm::dvec3(inverse * glm::dvec4(d, 0)), 1e-4));
        EXPECT_TRUE(near(node.inverseTransformDirection(s), glm::inverse(rotation) * d, 1e-5));
        // Round trips.
        EXPECT_TRUE(near(node.inverseTransformPoint(node.transformPoint(s)), d, 1e-4));
        EXPECT_TRUE(near(node.inverseTransformVector(node.transformVector(s)), d, 1e-4));
        EXPECT_TRUE(near(node.inverseTransformDirection(node.transformDirection(s)), d, 1e-5));
    }
}

}  // namespace
}  // namespace sg
