// Mover: W/S drive, A/D turn, L looks at the camera, R toggles circling it; one held key acts
// per frame in the lecture's order, R's toggle on its own.

#include <gtest/gtest.h>

#include <ostream>
#include <string>

#include "behaviour_support.hpp"
#include "sg/behaviours/mover.hpp"

namespace sg {
namespace {

using test::aboutAxis;
using test::near;
using test::sameRotation;

// SimpleTransform: the cube at the origin, a camera at (0, 1, -10) looking at it.
struct SimpleTransform : ::testing::Test {
    Scene scene;
    Transform cube = scene.create("Cube");
    Transform camera = scene.create("Main Camera");
    Mover& mover = scene.addBehaviour<Mover>(cube);
    void SetUp() override {
        camera.setLocalPosition({0, 1, -10});
        scene.cameras().set(camera.handle(), {});
    }
    void run(double endTime, std::string_view script) {
        test::run(scene, endTime, 1.0 / 60.0, script);
    }
};

struct KeyCase {
    const char* name;
    const char* script;  // events in [0, 2); the run lasts 2 s
    glm::dvec3 position;
    glm::dquat rotation;
};

void PrintTo(const KeyCase& c, std::ostream* os) {
    *os << c.name;
}

class MoverKeys : public SimpleTransform, public ::testing::WithParamInterface<KeyCase> {};

TEST_P(MoverKeys, ActAsTheLectureSays) {
    run(2.0, GetParam().script);
    EXPECT_TRUE(near(cube.position(), GetParam().position));
    EXPECT_TRUE(sameRotation(cube.rotation(), GetParam().rotation));
}

const glm::dquat kIdentity(1, 0, 0, 0);

INSTANTIATE_TEST_SUITE_P(
    Mover, MoverKeys,
    ::testing::Values(
        KeyCase{"NothingHeld", "", {0, 0, 0}, kIdentity},
        // 10 units per second along the cube's own forward, +Z.
        KeyCase{"WForOneSecond", "0 down W\n1 up W\n", {0, 0, 10}, kIdentity},
        KeyCase{"SForHalfASecond", "0.5 down S\n1 up S\n", {0, 0, -5}, kIdentity},
        // 90 degrees per second about up: D turns forward from +Z to +X, A the other way.
        KeyCase{"DForOneSecond", "0 down D\n1 up D\n", {0, 0, 0}, aboutAxis(90, {0, 1, 0})},
        KeyCase{"AForOneSecond", "0 down A\n1 up A\n", {0, 0, 0}, aboutAxis(-90, {0, 1, 0})},
        // Turn, then drive: W moves along the turned forward.
        KeyCase{"DThenW",
                "0 down D\n1 up D\n1 down W\n1.5 up W\n",
                {5, 0, 0},
                aboutAxis(90, {0, 1, 0})},
        // One key per frame, W first: W and D together only drive.
        KeyCase{"WBeatsD", "0 down D\n0 down W\n1 up W\n1 up D\n", {0, 0, 10}, kIdentity},
        // S beats A, so A acts only once S is up.
        KeyCase{"SBeatsA",
                "0 down A\n0 down S\n0.5 up S\n1 up A\n",
                {0, 0, -5},
                aboutAxis(-45, {0, 1, 0})}),
    [](const auto& info) { return std::string(info.param.name); });

TEST_F(SimpleTransform, DTurnsForwardToPlusX) {
    run(1.0, "0 down D\n");
    EXPECT_TRUE(near(cube.forward(), {1, 0, 0}));
}

TEST_F(SimpleTransform, LLooksAtTheMainCamera) {
    cube.setLocalPosition({3, 0, 2});
    run(0.5, "0.2 tap L\n");
    EXPECT_TRUE(near(cube.forward(), glm::normalize(glm::dvec3(0, 1, -10) - glm::dvec3(3, 0, 2))));
    EXPECT_GT(cube.up().y, 0.9f);  // up stays up
}

// A tap of R starts circling the camera about the world up axis at 90 degrees per second; the
// cube turns with it, as RotateAround does. A second tap stops it.
TEST_F(SimpleTransform, RCirclesTheMainCamera) {
    run(1.0, "0 tap R\n");
    EXPECT_TRUE(mover.isRotating);
    const glm::dvec3 c(0, 1, -10);
    const glm::dquat quarter = aboutAxis(90, {0, 1, 0});
    EXPECT_TRUE(near(cube.position(), c + quarter * (glm::dvec3(0, 0, 0) - c)));  // (10, 0, -10)
    EXPECT_TRUE(sameRotation(cube.rotation(), quarter));
    test::run(scene, 3.0, 1.0 / 60.0, "1 tap R\n");
    EXPECT_FALSE(mover.isRotating);
    EXPECT_TRUE(near(cube.position(), {10, 0, -10}));
}

// The lecture flips isRotating on every frame R is held; a second of holding is one toggle.
TEST_F(SimpleTransform, HoldingRTogglesOnce) {
    run(1.0, "0 down R\n");
    EXPECT_TRUE(mover.isRotating);
    EXPECT_TRUE(near(cube.position(), {10, 0, -10}));
}

// R is not in the else-if chain: holding W does not block it, and both act in the same frames.
TEST_F(SimpleTransform, RTogglesWhileWIsHeld) {
    run(1.0, "0 down W\n0 tap R\n1 up W\n");
    EXPECT_TRUE(mover.isRotating);
    EXPECT_GT(glm::length(glm::dvec3(cube.position()) - glm::dvec3(0, 0, 10)), 1.0);  // not only W
}

TEST(Mover, WithoutACameraLAndRDoNothing) {
    Scene scene;
    Transform cube = scene.create("Cube");
    cube.setLocalPosition({1, 2, 3});
    Mover& mover = scene.addBehaviour<Mover>(cube);
    test::run(scene, 1.0, 1.0 / 60.0, "0 down L\n0 tap R\n");
    EXPECT_TRUE(mover.isRotating);
    EXPECT_EQ(cube.position(), glm::vec3(1, 2, 3));
    EXPECT_EQ(cube.localRotation(), glm::quat(1, 0, 0, 0));
}

TEST(Mover, SpeedsAreParameters) {
    Scene scene;
    Transform cube = scene.create("Cube");
    Mover& mover = scene.addBehaviour<Mover>(cube);
    mover.speed = 2.0f;
    test::run(scene, 2.0, 1.0 / 60.0, "0 down W\n");
    EXPECT_TRUE(near(cube.position(), {0, 0, 4}));
}

struct LongDriveCase {
    const char* name;
    const char* key;  // held from 0
    double dt;
    glm::dvec3 position;
    glm::dquat rotation;
};

void PrintTo(const LongDriveCase& c, std::ostream* os) {
    *os << c.name;
}

class MoverLongDrive : public ::testing::TestWithParam<LongDriveCase> {};

// 1000 s of one key: the distance and the angle are totalled in double, so the cube ends within
// a float's rounding of speed * t whatever the step, where a float translate() per step ended
// 5 units off at 50 Hz (and 339 units short of 100000 after 10000 s at 60 Hz).
TEST_P(MoverLongDrive, EndsAtSpeedTimesTime) {
    const LongDriveCase& c = GetParam();
    Scene scene;
    Transform cube = scene.create("Cube");
    Mover& mover = scene.addBehaviour<Mover>(cube);
    mover.turnSpeed = 137.0f;
    test::run(scene, 1000.0, c.dt, std::string("0 down ") + c.key + "\n");
    EXPECT_TRUE(near(cube.localPosition(), c.position, 1e-3));  // a float's step at 10000 is 1e-3
    EXPECT_TRUE(sameRotation(cube.localRotation(), c.rotation, 4e-7));
}

INSTANTIATE_TEST_SUITE_P(
    Mover, MoverLongDrive,
    ::testing::Values(
        LongDriveCase{"WAt60Hz", "W", 1.0 / 60.0, {0, 0, 10000}, kIdentity},
        LongDriveCase{"WAt50Hz", "W", 0.02, {0, 0, 10000}, kIdentity},
        LongDriveCase{"SAt50Hz", "S", 0.02, {0, 0, -10000}, kIdentity},
        LongDriveCase{"DAt60Hz", "D", 1.0 / 60.0, {0, 0, 0}, aboutAxis(137000, {0, 1, 0})},
        LongDriveCase{"AAt50Hz", "A", 0.02, {0, 0, 0}, aboutAxis(-137000, {0, 1, 0})}),
    [](const auto& info) { return std::string(info.param.name); });

// Whatever else moves the cube becomes where the drive goes on from: a position set between
// steps, and a parent that moves, turns and scales (W moves world units along the cube's world
// forward, whatever the parent's scale, as Unity's Translate does).
TEST(Mover, DrivesOnFromWhereOthersPutIt) {
    Scene scene;
    Transform parent = scene.create("Parent");
    Transform cube = scene.create("Cube", parent);
    scene.addBehaviour<Mover>(cube);
    Input input;  // W stays held from run to run
    test::run(scene, 1.0, 1.0 / 60.0, "0 down W\n", &input);
    cube.setLocalPosition({5, 0, 0});
    test::run(scene, 2.0, 1.0 / 60.0, {}, &input);
    EXPECT_TRUE(near(cube.position(), {5, 0, 10}));
    parent.setLocalPosition({0, 3, 0});
    parent.setLocalRotation(glm::quat(aboutAxis(90, {0, 1, 0})));  // forward: +X
    parent.setLocalScale(glm::vec3(2.0f));
    const glm::vec3 before = cube.position();
    test::run(scene, 2.5, 1.0 / 60.0, {}, &input);
    EXPECT_TRUE(near(cube.position(), glm::dvec3(before) + glm::dvec3(5, 0, 0)));
}

}  // namespace
}  // namespace sg
