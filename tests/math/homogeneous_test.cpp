// Tests of sg/math/homogeneous.hpp: to and from homogeneous coordinates, and matrices applied to
// points (with and without the divide by w) and to directions.
#include "sg/math/homogeneous.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "sg/math/angle.hpp"

namespace {

using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat4 = glm::dmat4;

constexpr double kNoNumber = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinite = std::numeric_limits<double>::infinity();
constexpr double kLargest = std::numeric_limits<double>::max();
constexpr double kSmallestDenormal = std::numeric_limits<double>::denorm_min();

TEST(Homogeneous, APointGetsWOne) {
    EXPECT_EQ(sg::toHomogeneous(Vec3(2, 6, -3)), Vec4(2, 6, -3, 1));
    EXPECT_EQ(sg::toHomogeneous(glm::vec3(2, 6, -3)), glm::vec4(2, 6, -3, 1));
}

struct FromCase {
    const char* name;
    Vec4 point;
    Vec3 expected;
    bool degenerate;
};

// Each degenerate case is a w (or a component) for which x / w is no finite point.
const FromCase kFromCases[] = {
    {"w one", {2, 6, -3, 1}, {2, 6, -3}, false},
    {"w two", {2, 6, -3, 2}, {1, 3, -1.5}, false},
    {"w negative", {2, 6, -3, -0.5}, {-4, -12, 6}, false},
    {"w tiny, quotient finite",
     {kSmallestDenormal, 0, -kSmallestDenormal, kSmallestDenormal},
     {1, 0, -1},
     false},
    {"w zero: a direction", {1, 0, 0, 0}, {0, 0, 0}, true},
    {"w minus zero", {1, 0, 0, -0.0}, {0, 0, 0}, true},
    {"all zero", {0, 0, 0, 0}, {0, 0, 0}, true},
    {"quotient overflows", {kLargest, 0, 0, 0.5}, {0, 0, 0}, true},
    {"w infinite", {1, 2, 3, kInfinite}, {0, 0, 0}, true},
    {"w NaN", {1, 2, 3, kNoNumber}, {0, 0, 0}, true},
    {"x NaN", {kNoNumber, 2, 3, 1}, {0, 0, 0}, true},
    {"z infinite", {1, 2, -kInfinite, 1}, {0, 0, 0}, true},
};

TEST(Homogeneous, FromHomogeneousDividesByWOrReportsThatThereIsNoPoint) {
    for (const FromCase& c : kFromCases) {
        SCOPED_TRACE(c.name);
        bool degenerate = !c.degenerate;
        EXPECT_EQ(sg::fromHomogeneous(c.point, &degenerate), c.expected);
        EXPECT_EQ(degenerate, c.degenerate);
        EXPECT_EQ(sg::fromHomogeneous(c.point), c.expected);  // without the report
    }
}

TEST(Homogeneous, TheLecturesPointTranslatedTenAlongX) {
    // (2, 6, -3, 1) moved 10 along x is (12, 6, -3, 1), whichever way it is applied.
    const Mat4 t = glm::translate(Mat4(1), Vec3(10, 0, 0));
    EXPECT_EQ(sg::multiplyPoint(t, Vec3(2, 6, -3)), Vec3(12, 6, -3));
    EXPECT_EQ(sg::multiplyPoint3x4(t, Vec3(2, 6, -3)), Vec3(12, 6, -3));
    // A direction is not moved.
    EXPECT_EQ(sg::multiplyVector(t, Vec3(2, 6, -3)), Vec3(2, 6, -3));
}

TEST(Homogeneous, ATrsMatrixGivesTheSamePointEitherWay) {
    const Mat4 m = glm::scale(
        glm::rotate(glm::translate(Mat4(1), Vec3(1.5, 0, 0)), sg::radians(45.0), Vec3(0, 0, 1)),
        Vec3(0.2));
    // The lecture's m1.MultiplyPoint(5, 0, 0): scaled to (1, 0, 0), turned 45 degrees, moved.
    const double h = std::sqrt(0.5);
    const Vec3 expected(1.5 + h, h, 0);
    EXPECT_LE(glm::distance(sg::multiplyPoint(m, Vec3(5, 0, 0)), expected), 1e-15);
    EXPECT_LE(glm::distance(sg::multiplyPoint3x4(m, Vec3(5, 0, 0)), expected), 1e-15);
    EXPECT_LE(glm::distance(sg::multiplyVector(m, Vec3(5, 0, 0)), Vec3(h, h, 0)), 1e-15);
}

TEST(Homogeneous, APerspectiveProjectionNeedsTheDivide) {
    // A camera at the origin looking down -Z, near 1, far 100: points on the near plane land at
    // depth -1 and on the far plane at +1 in normalized device coordinates, only after the divide.
    const Mat4 projection = glm::perspective(sg::radians(90.0), 1.0, 1.0, 100.0);
    const Vec3 nearCentre = sg::multiplyPoint(projection, Vec3(0, 0, -1));
    const Vec3 farCorner = sg::multiplyPoint(projection, Vec3(100, 100, -100));
    EXPECT_NEAR(nearCentre.z, -1, 1e-15);
    EXPECT_LE(glm::distance(farCorner, Vec3(1, 1, 1)), 1e-13);
    // The same point farther away lands nearer the centre: the perspective divide.
    const Vec3 closer = sg::multiplyPoint(projection, Vec3(1, 0, -2));
    const Vec3 farther = sg::multiplyPoint(projection, Vec3(1, 0, -4));
    EXPECT_DOUBLE_EQ(closer.x, 0.5);
    EXPECT_DOUBLE_EQ(farther.x, 0.25);
    // Without it the bottom row is ignored and the x stays 1: wrong for a projection.
    EXPECT_DOUBLE_EQ(sg::multiplyPoint3x4(projection, Vec3(1, 0, -4)).x, 1);
    // A point on the eye plane (z = 0) has w = 0: no image.
    bool degenerate = false;
    EXPECT_EQ(sg::multiplyPoint(projection, Vec3(1, 1, 0), &degenerate), Vec3(0));
    EXPECT_TRUE(degenerate);
}

TEST(Homogeneous, FloatBehavesAsDouble) {
    const glm::mat4 projection = glm::perspective(sg::radians(90.0f), 1.0f, 1.0f, 100.0f);
    EXPECT_FLOAT_EQ(sg::multiplyPoint(projection, glm::vec3(1, 0, -2)).x, 0.5f);
    bool degenerate = false;
    EXPECT_EQ(sg::fromHomogeneous(glm::vec4(1e30f, 0, 0, 1e-30f), &degenerate), glm::vec3(0));
    EXPECT_TRUE(degenerate);
}

}  // namespace
