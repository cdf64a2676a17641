// Axis/angle pairs and rotation vectors: the lecture's formulas, the canonical form, degenerate
// input and tiny angles.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/ext/matrix_relational.hpp>
#include <glm/ext/quaternion_relational.hpp>
#include <glm/gtc/quaternion.hpp>

#include "sg/math/angle.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/rotation_matrix.hpp"
#include "support/epsilon.hpp"
#include "support/random_rotations.hpp"

namespace sg {
namespace {

using sg::test::kEpsilon;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

struct AxisAngleCase {
    std::string name;
    AxisAngle<double> axisAngle;
    glm::dquat expected;
};

TEST(AxisAngleToQuaternion, IsAxisSinHalfAngleAndCosHalfAngle) {
    const double h = std::sqrt(0.5);
    const std::vector<AxisAngleCase> cases = {
        {"90 about Z", {{0, 0, 1}, pi<double> / 2}, glm::dquat(h, 0, 0, h)},
        {"axis need not be unit", {{0, 0, 5}, pi<double> / 2}, glm::dquat(h, 0, 0, h)},
        {"120 about (1, 1, 1)", {{1, 1, 1}, 2 * pi<double> / 3}, glm::dquat(0.5, 0.5, 0.5, 0.5)},
        {"negative angle", {{0, 1, 0}, -pi<double> / 2}, glm::dquat(h, 0, -h, 0)},
        {"full turn is -identity", {{1, 0, 0}, 2 * pi<double>}, glm::dquat(-1, 0, 0, 0)},
        {"zero angle", {{0, 1, 0}, 0.0}, glm::dquat(1, 0, 0, 0)},
        // 1e-200 squared underflows; the direction must survive anyway.
        {"tiny axis", {{0, 1e-200, 0}, pi<double> / 2}, glm::dquat(h, 0, h, 0)},
    };
    for (const AxisAngleCase& c : cases) {
        SCOPED_TRACE(c.name);
        bool degenerate = true;
        const glm::dquat q = toQuat(c.axisAngle, &degenerate);
        EXPECT_FALSE(degenerate);
        // sin, cos and the axis division each round once.
        EXPECT_TRUE(glm::all(glm::equal(q, c.expected, 2 * kEpsilon<double>)))
            << q.x << " " << q.y << " " << q.z << " " << q.w;
    }
}

TEST(AxisAngleToQuaternion, DegenerateInputGivesIdentity) {
    const std::vector<std::pair<std::string, AxisAngle<double>>> cases = {
        {"zero axis", {{0, 0, 0}, 1.0}},        {"NaN axis", {{kNaN, 0, 1}, 1.0}},
        {"infinite axis", {{0, kInf, 0}, 1.0}}, {"NaN angle", {{0, 0, 1}, kNaN}},
        {"infinite angle", {{0, 0, 1}, -kInf}},
    };
    for (const auto& [name, axisAngle] : cases) {
        SCOPED_TRACE(name);
        bool degenerate = false;
        EXPECT_EQ(toQuat(axisAngle, &degenerate), glm::dquat(1, 0, 0, 0));
        EXPECT_TRUE(degenerate);
        EXPECT_EQ(toQuat(axisAngle), glm::dquat(1, 0, 0, 0));  // no out-parameter is fine too
    }
}

struct CanonicalCase {
    std::string name;
    glm::dquat rotation;
    glm::dvec3 axis;
    double angle;
};

TEST(QuaternionToAxisAngle, ReturnsTheCanonicalForm) {
    const double h = std::sqrt(0.5);
    const std::vector<CanonicalCase> cases = {
        {"identity", glm::dquat(1, 0, 0, 0), {1, 0, 0}, 0.0},
        {"minus identity", glm::dquat(-1, 0, 0, 0), {1, 0, 0}, 0.0},
        {"zero quaternion", glm::dquat(0, 0, 0, 0), {1, 0, 0}, 0.0},
        {"90 about Z", glm::dquat(h, 0, 0, h), {0, 0, 1}, pi<double> / 2},
        {"270 about Z is 90 about -Z", glm::dquat(-h, 0, 0, h), {0, 0, -1}, pi<double> / 2},
        {"half turn about Y", glm::dquat(0, 0, 1, 0), {0, 1, 0}, pi<double>},
        {"not unit length", glm::dquat(2 * h, 0, 2 * h, 0), {0, 1, 0}, pi<double> / 2},
    };
    for (const CanonicalCase& c : cases) {
        SCOPED_TRACE(c.name);
        const AxisAngle<double> a = toAxisAngle(c.rotation);
        EXPECT_TRUE(glm::all(glm::equal(a.axis, c.axis, kEpsilon<double>)));
        EXPECT_NEAR(a.angle, c.angle, 2 * kEpsilon<double>);  // one atan2, doubled
    }
}

TEST(QuaternionToAxisAngle, TinyAnglesKeepEveryDigit) {
    // The lecture's 2 acos(w) would give 0 or 2.1e-8 here (w rounds to 1 or 1 - eps).
    const double angle = 1e-12;
    const glm::dvec3 axis(0.6, 0.0, -0.8);
    const AxisAngle<double> a = toAxisAngle(toQuat(AxisAngle<double>{axis, angle}));
    EXPECT_NEAR(a.angle / angle, 1.0, 4 * kEpsilon<double>);
    EXPECT_TRUE(glm::all(glm::equal(a.axis, axis, 2 * kEpsilon<double>)));
}

TEST(RotationVector, LengthIsTheAngle) {
    const RotationVector<double> v = toRotationVector(glm::angleAxis(1.25, glm::dvec3(0, 0, -1)));
    EXPECT_TRUE(glm::all(glm::equal(v.value, glm::dvec3(0, 0, -1.25), 4 * kEpsilon<double>)));
    EXPECT_EQ(toRotationVector(glm::dquat(1, 0, 0, 0)).value, glm::dvec3(0.0));
}

TEST(RotationVector, ZeroIsExactlyTheIdentity) {
    EXPECT_EQ(toQuat(RotationVector<double>{}), glm::dquat(1, 0, 0, 0));
    EXPECT_EQ(toQuat(RotationVector<float>{}), glm::quat(1, 0, 0, 0));
}

TEST(RotationVector, MatchesAxisAngleOnBothSidesOfTheSeriesCutoff) {
    // The series for sin(x)/x takes over near epsilon^(1/4) = 1.2e-4 (double), 0.019 (float).
    for (double length : {1e-6, 1e-5, 1.1e-4, 1.3e-4, 1e-3, 0.5, 3.0, 3 * pi<double>}) {
        SCOPED_TRACE(length);
        const glm::dvec3 axis = glm::normalize(glm::dvec3(1, -2, 2));
        const glm::dquat q = toQuat(RotationVector<double>{axis * length});
        EXPECT_TRUE(
            glm::all(glm::equal(q, toQuat(AxisAngle<double>{axis, length}), 2 * kEpsilon<double>)));
    }
    for (float length : {0.01f, 0.018f, 0.02f, 0.1f}) {
        SCOPED_TRACE(length);
        const glm::vec3 axis(0.0f, 0.6f, 0.8f);
        const glm::quat q = toQuat(RotationVector<float>{axis * length});
        const float epsilon = std::numeric_limits<float>::epsilon();
        EXPECT_TRUE(glm::all(glm::equal(q, toQuat(AxisAngle<float>{axis, length}), 2 * epsilon)));
    }
}

TEST(RotationVector, TinyVectorsRoundTripExactly) {
    // Float squares of 3e-30 underflow to 0; the vector must still come back, to the last digit
    // or two (one division, one multiplication, one atan2).
    const glm::vec3 tiny(3e-30f, -4e-30f, 0.0f);
    const glm::quat q = toQuat(RotationVector<float>{tiny});
    EXPECT_EQ(q.w, 1.0f);
    const glm::vec3 back = toRotationVector(q).value;
    const float epsilon = std::numeric_limits<float>::epsilon();
    EXPECT_NEAR(back.x / tiny.x, 1.0f, 4 * epsilon);
    EXPECT_NEAR(back.y / tiny.y, 1.0f, 4 * epsilon);
    EXPECT_EQ(back.z, 0.0f);

    const glm::dvec3 small(3e-20, -4e-20, 1e-20);
    const glm::dvec3 backSmall = toRotationVector(toQuat(RotationVector<double>{small})).value;
    EXPECT_TRUE(glm::all(glm::equal(backSmall / small, glm::dvec3(1.0), 4 * kEpsilon<double>)));
}

// The lecture's expanded matrix, row by row as printed (stored m[column][row]).
glm::dmat3 lectureRodrigues(const glm::dvec3& a, double t) {
    const double c = std::cos(t), s = std::sin(t);
    glm::dmat3 m;
    m[0][0] = a.x * a.x + c * (1 - a.x * a.x);
    m[1][0] = a.x * a.y * (1 - c) - a.z * s;
    m[2][0] = a.x * a.z * (1 - c) + a.y * s;
    m[0][1] = a.x * a.y * (1 - c) + a.z * s;
    m[1][1] = a.y * a.y + c * (1 - a.y * a.y);
    m[2][1] = a.y * a.z * (1 - c) - a.x * s;
    m[0][2] = a.x * a.z * (1 - c) - a.y * s;
    m[1][2] = a.y * a.z * (1 - c) + a.x * s;
    m[2][2] = a.z * a.z + c * (1 - a.z * a.z);
    return m;
}

TEST(AxisAngleToMatrix, IsTheLecturesRodriguesFormula) {
    const glm::dvec3 axis = glm::dvec3(1, -2, 2) / 3.0;
    const double angle = 1.1;
    const glm::dmat3 m = toMat3(AxisAngle<double>{axis * 7.0, angle});  // axis normalized first
    const glm::dmat3 expected = lectureRodrigues(axis, angle);
    for (int row = 0; row < 3; ++row) {
        for (int column = 0; column < 3; ++column) {
            // Same terms, rounded in a different order: a few ulps.
            EXPECT_NEAR(m[column][row], expected[column][row], 4 * kEpsilon<double>)
                << row << column;
        }
    }
    EXPECT_TRUE(glm::all(
        glm::equal(m, toMat3(toQuat(AxisAngle<double>{axis, angle})), 4 * kEpsilon<double>)));
    EXPECT_TRUE(glm::all(glm::equal(toMat3(AxisAngle<double>{{1, 0, 0}, angle}), rotationX(angle),
                                    kEpsilon<double>)));
}

TEST(AxisAngleToMatrix, SmallAnglesKeepTheSymmetricPart) {
    // 1 - cos(1e-9) is 0 in double; the symmetric part a a^T (1 - cos) = theta^2 / 6 must not be.
    const double angle = 1e-9;
    const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 1, 1));
    const glm::dmat3 m = toMat3(AxisAngle<double>{axis, angle});
    const double symmetric = (m[1][0] + m[0][1]) / 2;
    EXPECT_NEAR(symmetric / (angle * angle / 6), 1.0, 1e-6);  // m[1][0] rounds at 1e-25
}

TEST(AxisAngleToMatrix, DegenerateAxisGivesIdentity) {
    EXPECT_EQ(toMat3(AxisAngle<double>{{0, 0, 0}, 1.0}), glm::dmat3(1.0));
    EXPECT_EQ(toMat3(AxisAngle<double>{{kNaN, 0, 0}, 1.0}), glm::dmat3(1.0));
    EXPECT_EQ(toMat3(AxisAngle<double>{{0, 1, 0}, kInf}), glm::dmat3(1.0));
}

}  // namespace
}  // namespace sg
