// The inspector's checks of typed camera, light and rotation numbers: what a scene file may hold
// passes, what would stop the scene from being drawn (a field of view of 0 or 180, an infinite
// intensity) or names no rotation (a zero quaternion or axis) is refused with a message, before it
// reaches the scene.
#include <gtest/gtest.h>

#include <limits>

#include <glm/trigonometric.hpp>

#include "edit_checks.hpp"
#include "sg/core/error.hpp"
#include "sg/math/quaternion.hpp"
#include "support/expect_error.hpp"

namespace sg::viewer {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

TEST(EditChecks, AFieldOfViewIsStrictlyBetween0And180Degrees) {
    EXPECT_FLOAT_EQ(cameraFovFromDegrees(60.0f), glm::radians(60.0f));
    EXPECT_FLOAT_EQ(cameraFovFromDegrees(0.5f), glm::radians(0.5f));
    EXPECT_FLOAT_EQ(cameraFovFromDegrees(179.5f), glm::radians(179.5f));
    for (const float degrees : {0.0f, -0.0f, 180.0f, -5.0f, 1e-9f, 181.0f, kInf, -kInf,
                                std::numeric_limits<float>::quiet_NaN()}) {
        EXPECT_THROW(cameraFovFromDegrees(degrees), Error) << degrees;
    }
    try {
        cameraFovFromDegrees(0.0f);
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
        EXPECT_STREQ(e.what(),
                     "camera fov 0 deg is outside 0..180 degrees (both excluded); kept "
                     "the old one");
    }
}

TEST(EditChecks, ALightIntensityIsFiniteAndNotNegative) {
    EXPECT_EQ(checkedLightIntensity(0.0f), 0.0f);
    EXPECT_EQ(checkedLightIntensity(2.5f), 2.5f);
    EXPECT_EQ(checkedLightIntensity(1e30f), 1e30f);
    for (const float intensity :
         {-1.0f, 1e31f, kInf, -kInf, std::numeric_limits<float>::quiet_NaN()}) {
        EXPECT_THROW(checkedLightIntensity(intensity), Error) << intensity;
    }
}

TEST(EditChecks, ATypedQuaternionOrAxisAngleMustNameARotation) {
    const float half[4] = {0.0f, 0.0f, 2.0f, 2.0f};  // any length: normalized
    EXPECT_NEAR(sg::angleBetween(rotationFromQuaternion(half),
                                 glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1))),
                0.0f, 1e-6f);
    EXPECT_NEAR(sg::angleBetween(rotationFromAxisAngle({0.0f, 0.0f, 3.0f}, 90.0f),
                                 glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1))),
                0.0f, 1e-6f);
    // The identity with w typed 0, and a component typed beyond float: no rotation.
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    EXPECT_TRUE(sg::test::throwsError([&] { rotationFromQuaternion(zero); },
                                      ErrorCode::InvalidArgument,
                                      "quat xyzw (0, 0, 0, 0) is no rotation; kept the old one"));
    const float huge[4] = {kInf, 0.0f, 0.0f, 1.0f};
    EXPECT_TRUE(sg::test::throwsError([&] { rotationFromQuaternion(huge); },
                                      ErrorCode::InvalidArgument,
                                      "quat xyzw (inf, 0, 0, 1) is no rotation; kept the old one"));
    EXPECT_TRUE(sg::test::throwsError(
        [&] { rotationFromAxisAngle(glm::vec3(0.0f), 30.0f); }, ErrorCode::InvalidArgument,
        "axis (0, 0, 0), angle 30 deg is no rotation; kept the old one"));
    EXPECT_TRUE(sg::test::throwsError(
        [&] {
            rotationFromAxisAngle({1.0f, 0.0f, 0.0f}, kInf);
        },
        ErrorCode::InvalidArgument,
        "axis (1, 0, 0), angle inf deg is no rotation; kept the old one"));
}

// 1e39 typed into a box reaches it as infinity: refused naming it, as the other rotation fields
// do, where the node's own refusal named the NaN rotation it made ("-nan").
TEST(EditChecks, TypedEulerAnglesMustBeFinite) {
    // In the sequence's order: ZXY's first box is Z.
    const EulerConvention intrinsicXyz{EulerOrder::XYZ, EulerFrame::Intrinsic};
    EXPECT_NEAR(sg::angleBetween(rotationFromEuler({90.0f, 0.0f, 0.0f}, kUnityEuler),
                                 glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1))),
                0.0f, 1e-6f);
    EXPECT_TRUE(sg::test::throwsError(
        [&] {
            rotationFromEuler({0.0f, 0.0f, kInf}, kUnityEuler);
        },
        ErrorCode::InvalidArgument, "Euler ZXY (0, 0, inf) deg is no rotation; kept the old one"));
    EXPECT_TRUE(sg::test::throwsError(
        [&] {
            rotationFromEuler({-kInf, 30.0f, std::numeric_limits<float>::quiet_NaN()},
                              intrinsicXyz);
        },
        ErrorCode::InvalidArgument,
        "Euler XYZ (-inf, 30, nan) deg is no rotation; kept the old one"));
}

// Any behaviour's number or vector, alike: a Spinner's speed typed as 1e39 was taken, and the
// scene paused on Play with the Spinner's refusal.
TEST(EditChecks, ATypedParameterNumberMustBeFinite) {
    const float speed = 90.0f, axis[3] = {0.0f, 1e30f, -3.0f};
    EXPECT_NO_THROW(checkParameterNumbers("speed", &speed, 1));
    EXPECT_NO_THROW(checkParameterNumbers("axis", axis, 3));
    EXPECT_TRUE(sg::test::throwsError([&] { checkParameterNumbers("speed", &kInf, 1); },
                                      ErrorCode::InvalidArgument,
                                      "speed inf is not a finite number; kept the old one"));
    const float bad[3] = {0.0f, -kInf, 1.0f};
    EXPECT_TRUE(sg::test::throwsError(
        [&] { checkParameterNumbers("axis", bad, 3); }, ErrorCode::InvalidArgument,
        "axis (0, -inf, 1) is not a finite number; kept the old one"));
}

}  // namespace
}  // namespace sg::viewer
