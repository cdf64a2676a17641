// Mover: W/S drive, A/D turn, L looks at the camera, R toggles circling it; one held key acts
// per frame in the lecture's order, R's toggle on its own.

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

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

// Circling the camera in closed form: the cube from `start` (facing +Z) turned by `degrees` about
// world +Y through `centre`.
struct CirclePose {
    glm::dvec3 position;
    glm::dquat rotation;
};
CirclePose circled(const glm::dvec3& start, const glm::dvec3& centre, double degrees) {
    const glm::dquat turn = aboutAxis(degrees, {0, 1, 0});
    return {centre + turn * (start - centre), turn};
}

struct LongCircleCase {
    const char* name;
    double seconds;
    double dt;
};

void PrintTo(const LongCircleCase& c, std::ostream* os) {
    *os << c.name;
}

class MoverLongCircle : public ::testing::TestWithParam<LongCircleCase> {};

// Hours of R: the angle is totalled in double and the pose written from it, so the cube stays
// on its circle (radius 10 about the camera's vertical) at the closed-form angle, whatever the
// step (7e-7 off it here). A float rotateAround() per step drifted off both, more than the
// tolerances at every step: after 10000 s at 60 Hz 1.6e-3 off, 1.7e-4 outside the radius and
// 1.2e-3 rad off the angle; after 1000 s at 30, 60 and 240 Hz 5e-5, 1.9e-4 and 2.4e-4 off.
TEST_P(MoverLongCircle, StaysOnTheCircleAtSpeedTimesTime) {
    const LongCircleCase& c = GetParam();
    Scene scene;
    Transform cube = scene.create("Cube");
    Transform camera = scene.create("Main Camera");
    camera.setLocalPosition({0, 1, -10});
    scene.cameras().set(camera.handle(), {});
    Mover& mover = scene.addBehaviour<Mover>(cube);
    mover.turnSpeed = 137.0f;
    test::run(scene, c.seconds, c.dt, "0 tap R\n");
    const glm::dvec3 centre(0, 1, -10);
    const CirclePose expected = circled({0, 0, 0}, centre, 137.0 * c.seconds);
    const glm::dvec3 offset = glm::dvec3(cube.position()) - centre;
    EXPECT_NEAR(glm::length(glm::dvec3(offset.x, 0, offset.z)), 10.0, 4e-6);  // float's rounding
    EXPECT_NEAR(offset.y, -1.0, 1e-6);
    EXPECT_TRUE(near(cube.position(), expected.position, 1e-5));
    EXPECT_TRUE(sameRotation(cube.rotation(), expected.rotation, 4e-7));
}

INSTANTIATE_TEST_SUITE_P(
    Mover, MoverLongCircle,
    ::testing::Values(LongCircleCase{"TenThousandSecondsAt60Hz", 10000.0, 1.0 / 60.0},
                      LongCircleCase{"AThousandSecondsAt30Hz", 1000.0, 1.0 / 30.0},
                      LongCircleCase{"AThousandSecondsAt60Hz", 1000.0, 1.0 / 60.0},
                      LongCircleCase{"AThousandSecondsAt240Hz", 1000.0, 1.0 / 240.0}),
    [](const auto& info) { return std::string(info.param.name); });

// The same hold of R at three steps ends in the same place, to a float's rounding (a float
// rotateAround() per step ended 2.0e-4 and 2.3e-4 apart).
TEST(Mover, CirclingDoesNotDependOnTheStep) {
    std::vector<glm::vec3> ends;
    for (const double dt : {1.0 / 30.0, 1.0 / 60.0, 1.0 / 240.0}) {
        Scene scene;
        Transform cube = scene.create("Cube");
        Transform camera = scene.create("Main Camera");
        camera.setLocalPosition({0, 1, -10});
        scene.cameras().set(camera.handle(), {});
        scene.addBehaviour<Mover>(cube).turnSpeed = 137.0f;
        test::run(scene, 1000.0, dt, "0 tap R\n");
        ends.push_back(cube.position());
    }
    EXPECT_TRUE(near(ends[0], glm::dvec3(ends[1]), 1e-5));
    EXPECT_TRUE(near(ends[2], glm::dvec3(ends[1]), 1e-5));
}

// The lecture's frame, step by step in double: the key's move or turn, then RotateAround.
CirclePose lectureFrames(char key, double seconds, double dt) {
    const glm::dvec3 centre(0, 1, -10), up(0, 1, 0);
    CirclePose pose{{0, 0, 0}, {1, 0, 0, 0}};
    for (double t = 0; t < seconds - dt / 2; t += dt) {
        if (key == 'W')
            pose.position += 10.0 * dt * (pose.rotation * glm::dvec3(0, 0, 1));
        if (key == 'D')
            pose.rotation = pose.rotation * aboutAxis(90.0 * dt, up);
        const glm::dquat turn = aboutAxis(90.0 * dt, up);
        pose = {centre + turn * (pose.position - centre), turn * pose.rotation};
    }
    return pose;
}

// R with W or D held: every frame takes the key's step, then circles from where it left the
// cube, as the lecture's Translate or Rotate and RotateAround do one after the other.
TEST(Mover, RComposesWithWAndDFrameByFrame) {
    for (const char key : {'W', 'D'}) {
        Scene other;
        Transform node = other.create("Cube");
        Transform eye = other.create("Main Camera");
        eye.setLocalPosition({0, 1, -10});
        other.cameras().set(eye.handle(), {});
        other.addBehaviour<Mover>(node);
        test::run(other, 2.0, 1.0 / 60.0, std::string("0 down ") + key + "\n0 tap R\n");
        const CirclePose expected = lectureFrames(key, 2.0, 1.0 / 60.0);
        EXPECT_TRUE(near(node.position(), expected.position)) << key;
        EXPECT_TRUE(sameRotation(node.rotation(), expected.rotation)) << key;
    }
}

// Whatever else moves the cube, or the camera, is where the circling goes on from: a position
// set between runs, a moved camera (a new centre), a parent that moves.
TEST(Mover, CirclesOnFromWhereOthersPutIt) {
    Scene scene;
    Transform parent = scene.create("Parent");
    Transform cube = scene.create("Cube", parent);
    Transform camera = scene.create("Main Camera");
    camera.setLocalPosition({0, 1, -10});
    scene.cameras().set(camera.handle(), {});
    scene.addBehaviour<Mover>(cube);
    test::run(scene, 1.0, 1.0 / 60.0, "0 tap R\n");
    EXPECT_TRUE(near(cube.position(), {10, 0, -10}));
    cube.setLocalPosition({0, 0, 0});  // the rotation stays a quarter turn
    test::run(scene, 2.0, 1.0 / 60.0);
    EXPECT_TRUE(near(cube.position(), {10, 0, -10}));
    EXPECT_TRUE(sameRotation(cube.rotation(), aboutAxis(180, {0, 1, 0})));
    camera.setLocalPosition({10, 1, 0});  // now a quarter turn about (10, y, 0)
    test::run(scene, 3.0, 1.0 / 60.0);
    EXPECT_TRUE(near(cube.position(), {0, 0, 0}));
    parent.setLocalPosition({0, 0, 5});  // carries the cube to (0, 0, 5): offset (-10, -1, 5)
    test::run(scene, 4.0, 1.0 / 60.0);
    EXPECT_TRUE(near(cube.position(), {15, 0, 10}));
    EXPECT_TRUE(sameRotation(cube.rotation(), kIdentity));
}

}  // namespace
}  // namespace sg
