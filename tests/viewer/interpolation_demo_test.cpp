// The lecture's Euler-versus-quaternion interpolation, checked against the scene file's cubes.
#include <gtest/gtest.h>

#include <cmath>

#include "interpolation_demo.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/math/quaternion.hpp"

namespace sg::viewer {
namespace {

TEST(InterpolationDemo, HalfwayIsWhatTheSceneFileHolds) {
    Scene s = loadSceneFile(SG_SOURCE_DIR "/assets/scenes/simple_transform.json",
                            BehaviourRegistry::withBuiltins());
    const glm::quat yellow = s.find(kEulerCubePath).localRotation();
    const glm::quat magenta = s.find(kSlerpCubePath).localRotation();
    EXPECT_EQ(eulerPathDegrees(kDemoStartT), glm::vec3(90.0f, 90.0f, 90.0f));
    EXPECT_NEAR(sg::angleBetween(eulerPathRotation(kDemoStartT), yellow), 0.0f, 1e-5f);
    EXPECT_NEAR(sg::angleBetween(slerpPathRotation(kDemoStartT), magenta), 0.0f, 1e-5f);
}

TEST(InterpolationDemo, TheEulerPathsEndsAreOneOrientationTheMiddleIsNot) {
    EXPECT_NEAR(sg::angleBetween(eulerPathRotation(0.0f), eulerPathRotation(1.0f)), 0.0f, 1e-5f);
    EXPECT_GT(sg::angleBetween(eulerPathRotation(0.0f), eulerPathRotation(0.5f)), 1.0f);
}

TEST(InterpolationDemo, SlerpTurnsAtConstantSpeed) {
    const float total = sg::angleBetween(slerpFrom(), slerpTo());
    for (float t : {0.1f, 0.25f, 0.6f, 0.9f}) {
        EXPECT_NEAR(sg::angleBetween(slerpFrom(), slerpPathRotation(t)), t * total, 1e-5f) << t;
    }
}

}  // namespace
}  // namespace sg::viewer
