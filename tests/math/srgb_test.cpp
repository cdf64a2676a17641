// The sRGB transfer curve (sg/math/srgb.hpp): linearToSrgb against IEC 61966-2-1's formula
// evaluated in double, on both pieces, at the joint, and outside 0..1 (no clamping).
#include <gtest/gtest.h>

#include <cmath>

#include <glm/vec3.hpp>

#include "sg/math/srgb.hpp"

namespace sg {
namespace {

struct SrgbRow {
    const char* what;
    float linear;
    double srgb;  // 12.92 c, or 1.055 c^(1/2.4) - 0.055, in double
};

constexpr SrgbRow kLinearToSrgb[] = {
    {"black", 0.0f, 0.0},
    {"the linear toe", 0.001f, 0.01292},
    {"the joint, on the toe", 0.0031308f, 0.040449936},
    {"just past the joint: the power curve", 0.01f, 0.09985282273412832},
    {"18% grey", 0.18f, 0.46135612950044164},
    {"half", 0.5f, 0.7353569830524495},
    {"white", 1.0f, 1.0},
    {"negative: the toe, not clamped", -0.01f, -0.1292},
    {"above white: the power curve, not clamped", 2.0f, 1.3532560461493863},
};

// Evaluated in double and rounded once to float: within half a float ulp of 1 (6e-8) of the
// exact curve, plus the rounding of the double evaluation, far below that.
constexpr double kSrgbTolerance = 6e-8;

TEST(Srgb, LinearToSrgbFollowsTheCurve) {
    for (const SrgbRow& row : kLinearToSrgb) {
        EXPECT_NEAR(linearToSrgb(row.linear), row.srgb, kSrgbTolerance) << row.what;
        const glm::vec3 three = linearToSrgb(glm::vec3(row.linear, 0.0f, 1.0f));
        EXPECT_NEAR(three.r, row.srgb, kSrgbTolerance) << row.what;
        EXPECT_EQ(three.g, 0.0f) << row.what;
        EXPECT_NEAR(three.b, 1.0f, kSrgbTolerance) << row.what;
    }
}

// The two pieces meet at the joint (0.0031308 linear, 0.04045 sRGB): the curve does not jump
// there. (The standard's rounded constants leave the power piece 2.6e-8 below the toe at the
// joint, in exact arithmetic; within kSrgbTolerance.)
TEST(Srgb, LinearToSrgbIsContinuousAtTheJoint) {
    constexpr float kJoint = 0.0031308f;
    EXPECT_NEAR(linearToSrgb(std::nextafter(kJoint, 1.0f)), linearToSrgb(kJoint), kSrgbTolerance);
}

// linearToSrgb undoes srgbToLinear (a value round trip, as glTF export then import makes).
TEST(Srgb, LinearToSrgbUndoesSrgbToLinear) {
    for (int i = 0; i <= 255; ++i) {
        const float srgb = float(i) / 255.0f;
        // Two roundings to float, each within half an ulp of 1.
        EXPECT_NEAR(linearToSrgb(srgbToLinear(srgb)), srgb, 2 * kSrgbTolerance) << i;
    }
}

// glTF export writes linear colours, import turns them back into sRGB: after one such round, the
// colour must not move again. (Computed in float, a light's green 0.9 crept by 25 ulps in 12
// rounds.) Every float sRGB value in steps of 2^-16, and the one the audit found.
TEST(Srgb, ARoundTripIsStableAfterTheFirst) {
    EXPECT_EQ(srgbToLinear(0.9f), 0.78741223f);
    int moved = 0;
    for (int i = 0; i <= 65536; ++i) {
        const float srgb = float(i) / 65536.0f;
        const float linear = srgbToLinear(srgb);
        const float again = srgbToLinear(linearToSrgb(linear));
        moved += again != linear;
        EXPECT_EQ(linearToSrgb(again), linearToSrgb(linear)) << srgb;
    }
    EXPECT_EQ(moved, 0);
}

}  // namespace
}  // namespace sg
