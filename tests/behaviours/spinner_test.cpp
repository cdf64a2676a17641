// Spinner: the angle is speed * t about the node's own axis; Space presses toggle it.

#include <gtest/gtest.h>

#include <cmath>
#include <ostream>

#include "behaviour_support.hpp"
#include "sg/behaviours/spinner.hpp"
#include "sg/math/angle.hpp"

namespace sg {
namespace {

using test::aboutAxis;
using test::sameRotation;
using test::unityQuat;

struct SpinnerCase {
    glm::vec3 axis;
    float speed;
    glm::vec3 startEuler;  // the node's rotation before it spins, Unity degrees
    double time;
};

void PrintTo(const SpinnerCase& c, std::ostream* os) {
    *os << "speed " << c.speed << " for " << c.time << " s";
}

class SpinnerMotion : public ::testing::TestWithParam<SpinnerCase> {};

// rotate(..., Space::Self) turns after the local rotation: local(t) = start * R(axis, speed t).
TEST_P(SpinnerMotion, AngleIsSpeedTimesTimeAboutTheLocalAxis) {
    const SpinnerCase& c = GetParam();
    Scene scene;
    Transform node = scene.create("Wheel");
    node.setLocalRotation(glm::quat(unityQuat(c.startEuler.x, c.startEuler.y, c.startEuler.z)));
    Spinner& spinner = scene.addBehaviour<Spinner>(node);
    spinner.axis = c.axis;
    spinner.speed = c.speed;
    simulate(scene, c.time, 1.0 / 60.0);
    const glm::dquat expected = unityQuat(c.startEuler.x, c.startEuler.y, c.startEuler.z) *
                                aboutAxis(double(c.speed) * c.time, glm::dvec3(c.axis));
    EXPECT_TRUE(sameRotation(node.localRotation(), expected));
}

INSTANTIATE_TEST_SUITE_P(
    Spinner, SpinnerMotion,
    ::testing::Values(SpinnerCase{{0, 0, 1}, 30, {0, 0, 0}, 1.0},     // the defaults
                      SpinnerCase{{0, 0, 1}, 30, {0, 0, 0}, 2.25},    // 67.5 degrees
                      SpinnerCase{{0, 0, 1}, 30, {0, 0, 0}, 12.0},    // a full turn and then some
                      SpinnerCase{{0, 0, 1}, 100, {0, 90, 90}, 0.5},  // a SimpleCar wheel
                      SpinnerCase{{0, 1, 0}, 60, {10, 0, 10}, 3.0},   // tilted, like the Sun
                      SpinnerCase{{1, 2, 2}, -45, {0, 0, 0}, 1.5}));  // any axis, backwards

struct LongRunCase {
    float speed;
    double time, dt;
};

void PrintTo(const LongRunCase& c, std::ostream* os) {
    *os << "speed " << c.speed << " for " << c.time << " s in steps of " << c.dt << " s";
}

class SpinnerLongRun : public ::testing::TestWithParam<LongRunCase> {};

// The angle is totalled in double: whatever the steps, the rotation is R(axis, speed t) to a
// float's rounding (1e-7 rad), where a float rotate() per step was off by up to 3e-4 rad after
// 1000 s, by an amount that changed with the step size.
TEST_P(SpinnerLongRun, StaysOnTheClosedFormWhateverTheStep) {
    const LongRunCase& c = GetParam();
    Scene scene;
    Transform node = scene.create("Planet");
    node.setLocalRotation(glm::quat(unityQuat(10, 0, 10)));
    Spinner& spinner = scene.addBehaviour<Spinner>(node);
    spinner.axis = {1, 2, 2};
    spinner.speed = c.speed;
    simulate(scene, c.time, c.dt);
    const glm::dquat expected =
        unityQuat(10, 0, 10) * aboutAxis(std::fmod(double(c.speed) * c.time, 720.0), {1, 2, 2});
    EXPECT_TRUE(sameRotation(node.localRotation(), expected, 4e-7));
}

INSTANTIATE_TEST_SUITE_P(
    Spinner, SpinnerLongRun,
    ::testing::Values(LongRunCase{333, 1000, 1.0 / 60.0}, LongRunCase{137, 1000, 1.0 / 60.0},
                      LongRunCase{333, 1000, 0.02}, LongRunCase{333, 1000, 0.1},
                      LongRunCase{100, 1000, 0.5}, LongRunCase{-137, 1000, 0.02},
                      LongRunCase{120, 1e7, 1000.0}, LongRunCase{333, 1e5, 7.0}));

// Alone on a node, a Spinner writes base * R(total); anything else that turns the node in
// between becomes the new base, so it composes step by step as rotate() calls would: here a
// second Spinner on the same node, and a behaviour that turns the node about a world axis.
struct WorldTurn : Behaviour {
    std::string_view typeName() const override { return "WorldTurn"; }
    void update(BehaviourContext& context) override {
        context.transform.rotate(glm::vec3(0, 1, 0), float(radians(20.0 * context.frame.deltaTime)),
                                 Space::World);
    }
};

TEST(Spinner, ComposesWithOtherWritersStepByStep) {
    const double dt = 1.0 / 60.0;
    for (const bool twoSpinners : {true, false}) {
        Scene scene;
        Transform node = scene.create("Both");
        Spinner& first = scene.addBehaviour<Spinner>(node);
        first.speed = 45.0f;
        if (twoSpinners) {
            Spinner& second = scene.addBehaviour<Spinner>(node);
            second.axis = {1, 0, 0};
            second.speed = 60.0f;
        } else {
            scene.addBehaviour<WorldTurn>(node);
        }
        simulate(scene, 2.0, dt);
        glm::dquat expected(1, 0, 0, 0);
        for (int i = 0; i < 120; ++i) {
            expected = expected * aboutAxis(45.0 * dt, {0, 0, 1});
            expected = twoSpinners ? expected * aboutAxis(60.0 * dt, {1, 0, 0})
                                   : aboutAxis(20.0 * dt, {0, 1, 0}) * expected;
        }
        EXPECT_TRUE(sameRotation(node.localRotation(), expected, 1e-5))
            << (twoSpinners ? "two Spinners" : "a Spinner and a world turn");
    }
}

// A rotation set between steps, or a new axis, is where the turning goes on from.
TEST(Spinner, GoesOnFromARotationSetOrAnAxisChangedBetweenSteps) {
    Scene scene;
    Transform node = scene.create("Wheel");
    Spinner& spinner = scene.addBehaviour<Spinner>(node);
    simulate(scene, 1.0, 1.0 / 60.0);
    node.setLocalRotation(glm::quat(unityQuat(0, 90, 0)));
    simulate(scene, 2.0, 1.0 / 60.0);
    EXPECT_TRUE(sameRotation(node.localRotation(), unityQuat(0, 90, 0) * aboutAxis(30, {0, 0, 1})));
    spinner.axis = {1, 0, 0};
    simulate(scene, 3.0, 1.0 / 60.0);
    EXPECT_TRUE(sameRotation(node.localRotation(), unityQuat(0, 90, 0) * aboutAxis(30, {0, 0, 1}) *
                                                       aboutAxis(30, {1, 0, 0})));
}

TEST(Spinner, SpinsByDefault) {
    Scene scene;
    Transform node = scene.create("Capsule");
    scene.addBehaviour<Spinner>(node);
    simulate(scene, 1.0, 1.0 / 60.0);
    EXPECT_TRUE(sameRotation(node.localRotation(), aboutAxis(30.0, {0, 0, 1})));
}

// Holding Space for a second is one press: one toggle, not one per frame.
TEST(Spinner, HoldingSpaceTogglesOnce) {
    Scene scene;
    Transform node = scene.create("Capsule");
    scene.addBehaviour<Spinner>(node);
    test::run(scene, 3.0, 1.0 / 60.0, "0.5 down Space\n1.5 up Space\n");
    EXPECT_TRUE(sameRotation(node.localRotation(), aboutAxis(30.0 * 0.5, {0, 0, 1})));
}

TEST(Spinner, SpaceTapsStopAndRestart) {
    Scene scene;
    Transform node = scene.create("Capsule");
    const Spinner& spinner = scene.addBehaviour<Spinner>(node);
    test::run(scene, 4.0, 1.0 / 60.0, "1 tap Space\n3 tap Space\n");
    EXPECT_TRUE(spinner.isRotating);
    // Spun over [0, 1) and [3, 4).
    EXPECT_TRUE(sameRotation(node.localRotation(), aboutAxis(30.0 * 2.0, {0, 0, 1})));
}

// The axis is local: under a turned parent the world axis is the parent's turned one.
TEST(Spinner, AxisIsInTheNodesFrame) {
    Scene scene;
    Transform sun = scene.create("Sun");
    sun.setLocalRotation(glm::quat(unityQuat(10, 0, 10)));
    Transform body = scene.create("SunObject", sun);
    scene.addBehaviour<Spinner>(body).speed = 10.0f;
    simulate(scene, 9.0, 1.0 / 60.0);
    EXPECT_TRUE(sameRotation(body.rotation(), unityQuat(10, 0, 10) * aboutAxis(90.0, {0, 0, 1})));
}

}  // namespace
}  // namespace sg
