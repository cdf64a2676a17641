// The inspector's checks of typed camera and light numbers: what a scene file may hold passes,
// what would stop the scene from being drawn (a field of view of 0 or 180, an infinite intensity)
// is refused with a message, before it reaches the scene.
#include <gtest/gtest.h>

#include <limits>

#include <glm/trigonometric.hpp>

#include "edit_checks.hpp"
#include "sg/core/error.hpp"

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

}  // namespace
}  // namespace sg::viewer
