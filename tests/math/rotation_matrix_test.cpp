// Elementary rotations, the lecture's quaternion <-> matrix formulas, Shepperd's method and the
// rotation-matrix test.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/ext/matrix_relational.hpp>
#include <glm/ext/quaternion_relational.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include "sg/core/error.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/rotation_matrix.hpp"
#include "support/epsilon.hpp"
#include "support/random_rotations.hpp"

namespace sg {
namespace {

using sg::test::kEpsilon;

struct ElementaryCase {
    std::string name;
    Axis axis;
    double angleDegrees;
    glm::dvec3 input;
    glm::dvec3 expected;
};

// Counter-clockwise seen from the axis tip, in a right-handed frame.
const std::vector<ElementaryCase> kElementaryCases = {
    {"Rz(90) takes +X to +Y", Axis::Z, 90, {1, 0, 0}, {0, 1, 0}},
    {"Rz(90) takes +Y to -X", Axis::Z, 90, {0, 1, 0}, {-1, 0, 0}},
    {"Rz(-90) takes +X to -Y", Axis::Z, -90, {1, 0, 0}, {0, -1, 0}},
    {"Rx(90) takes +Y to +Z", Axis::X, 90, {0, 1, 0}, {0, 0, 1}},
    {"Rx(90) takes +Z to -Y", Axis::X, 90, {0, 0, 1}, {0, -1, 0}},
    {"Ry(90) takes +Z to +X", Axis::Y, 90, {0, 0, 1}, {1, 0, 0}},
    {"Ry(90) takes +X to -Z", Axis::Y, 90, {1, 0, 0}, {0, 0, -1}},
    {"Rx(180) takes +Y to -Y", Axis::X, 180, {0, 1, 0}, {0, -1, 0}},
    {"Rz(45) keeps +Z", Axis::Z, 45, {0, 0, 1}, {0, 0, 1}},
};

TEST(ElementaryRotation, TurnsCounterClockwiseSeenFromTheAxisTip) {
    for (const ElementaryCase& c : kElementaryCases) {
        SCOPED_TRACE(c.name);
        const glm::dvec3 actual = rotationAbout(c.axis, radians(c.angleDegrees)) * c.input;
        // cos(fl(pi / 2)) is 6e-17, not 0: the angle itself is off by that much.
        EXPECT_TRUE(glm::all(
            glm::lessThanEqual(glm::abs(actual - c.expected), glm::dvec3(kEpsilon<double>))))
            << actual.x << " " << actual.y << " " << actual.z;
    }
}

TEST(ElementaryRotation, NamedFunctionsAreRotationAbout) {
    const double angle = 0.7;
    EXPECT_EQ(rotationX(angle), rotationAbout(Axis::X, angle));
    EXPECT_EQ(rotationY(angle), rotationAbout(Axis::Y, angle));
    EXPECT_EQ(rotationZ(angle), rotationAbout(Axis::Z, angle));
}

TEST(ElementaryRotation, MatchesTheLecturesComponentFormulas) {
    const double t = 0.7, c = std::cos(t), s = std::sin(t);
    const double x = 0.3, y = -1.2, z = 2.5;
    const glm::dvec3 p(x, y, z);
    // Each entry is one product of two exact-ish numbers plus one more: a couple of roundings.
    const glm::dvec3 tolerance(4 * kEpsilon<double>);
    EXPECT_TRUE(glm::all(glm::lessThanEqual(
        glm::abs(rotationZ(t) * p - glm::dvec3(x * c - y * s, x * s + y * c, z)), tolerance)));
    EXPECT_TRUE(glm::all(glm::lessThanEqual(
        glm::abs(rotationX(t) * p - glm::dvec3(x, y * c - z * s, y * s + z * c)), tolerance)));
    EXPECT_TRUE(glm::all(glm::lessThanEqual(
        glm::abs(rotationY(t) * p - glm::dvec3(x * c + z * s, y, -x * s + z * c)), tolerance)));
}

TEST(ElementaryRotation, InverseIsTransposeAndNegativeAngle) {
    for (Axis axis : {Axis::X, Axis::Y, Axis::Z}) {
        const glm::dmat3 r = rotationAbout(axis, 1.3);
        // sin is odd and cos even in the C library, so these two are exact.
        EXPECT_EQ(glm::transpose(r), rotationAbout(axis, -1.3));
        EXPECT_TRUE(
            glm::all(glm::equal(r * glm::transpose(r), glm::dmat3(1.0), 2 * kEpsilon<double>)));
    }
}

TEST(ElementaryRotation, RejectsAnAxisOutsideXYZ) {
    try {
        rotationAbout(static_cast<Axis>(7), 1.0);
        FAIL() << "no exception";
    } catch (const Error& error) {
        EXPECT_EQ(error.code(), ErrorCode::InvalidArgument);
        EXPECT_STREQ(error.what(), "rotationAbout(): axis is not X, Y or Z");
    }
}

// The lecture's matrix for a unit quaternion, written out entry by entry (row, column).
glm::dmat3 lectureMatrix(double x, double y, double z, double w) {
    glm::dmat3 m;
    m[0][0] = 1 - 2 * y * y - 2 * z * z;
    m[1][0] = 2 * x * y - 2 * w * z;
    m[2][0] = 2 * x * z + 2 * w * y;
    m[0][1] = 2 * x * y + 2 * w * z;
    m[1][1] = 1 - 2 * x * x - 2 * z * z;
    m[2][1] = 2 * y * z - 2 * w * x;
    m[0][2] = 2 * x * z - 2 * w * y;
    m[1][2] = 2 * y * z + 2 * w * x;
    m[2][2] = 1 - 2 * x * x - 2 * y * y;
    return m;
}

TEST(QuaternionToMatrix, IsTheLecturesFormulaEntryByEntry) {
    const double n = std::sqrt(30.0);
    const double x = 1 / n, y = 2 / n, z = 3 / n, w = 4 / n;
    const glm::dmat3 expected = lectureMatrix(x, y, z, w);
    // Both sides compute the same few products; they may round differently by an ulp or two.
    const double tolerance = 4 * kEpsilon<double>;
    for (double scale : {1.0, 3.0, 1e-30, 1e30}) {  // normalized first, so the scale is lost
        SCOPED_TRACE(scale);
        const glm::dmat3 m = toMat3(glm::dquat(scale * w, scale * x, scale * y, scale * z));
        for (int row = 0; row < 3; ++row) {
            for (int column = 0; column < 3; ++column)
                EXPECT_NEAR(m[column][row], expected[column][row], tolerance) << row << column;
        }
    }
}

TEST(QuaternionToMatrix, ColumnsAreTheRotatedAxes) {
    const glm::dquat q = glm::normalize(glm::dquat(0.3, -0.5, 0.7, 0.4));
    const glm::dmat3 m = toMat3(q);
    for (int i = 0; i < 3; ++i) {
        glm::dvec3 axis(0.0);
        axis[i] = 1;
        EXPECT_TRUE(glm::all(glm::equal(m[i], q * axis, 4 * kEpsilon<double>)))
            << i;  // GLM's q v q*
    }
}

TEST(QuaternionToMatrix, ElementaryQuaternionsGiveElementaryMatrices) {
    const double angle = 2.1, c = std::cos(angle / 2), s = std::sin(angle / 2);
    EXPECT_TRUE(glm::all(
        glm::equal(toMat3(glm::dquat(c, s, 0, 0)), rotationX(angle), 4 * kEpsilon<double>)));
    EXPECT_TRUE(glm::all(
        glm::equal(toMat3(glm::dquat(c, 0, s, 0)), rotationY(angle), 4 * kEpsilon<double>)));
    EXPECT_TRUE(glm::all(
        glm::equal(toMat3(glm::dquat(c, 0, 0, s)), rotationZ(angle), 4 * kEpsilon<double>)));
}

TEST(QuaternionToMatrix, ZeroOrNonFiniteQuaternionGivesIdentity) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (const glm::dquat& q : {glm::dquat(0, 0, 0, 0), glm::dquat(nan, 0, 0, 0),
                                glm::dquat(1, inf, 0, 0), glm::dquat(0, 0, nan, 1)}) {
        EXPECT_EQ(toMat3(q), glm::dmat3(1.0));
    }
}

TEST(QuaternionToMatrix, Mat4EmbedsMat3) {
    const glm::dquat q = glm::normalize(glm::dquat(0.9, 0.1, -0.3, 0.2));
    const glm::dmat4 m = toMat4(q);
    EXPECT_EQ(glm::dmat3(m), toMat3(q));
    EXPECT_EQ(m[3], glm::dvec4(0, 0, 0, 1));
    EXPECT_EQ(glm::dvec4(m[0][3], m[1][3], m[2][3], m[3][3]), glm::dvec4(0, 0, 0, 1));
}

struct ShepperdCase {
    std::string name;
    glm::dquat rotation;  // expected back, w >= 0
};

glm::dquat fromAxisAngle(glm::dvec3 axis, double degrees) {
    return glm::angleAxis(radians(degrees), glm::normalize(axis));
}

// One case per branch of Shepperd's method, and the half turns, where w = 0 and the lecture's
// w-only formula divides by zero.
const std::vector<ShepperdCase> kShepperdCases = {
    {"w largest", fromAxisAngle({1, 2, 3}, 40)},
    {"x largest", fromAxisAngle({0.9, 0.3, 0.2}, 160)},
    {"y largest", fromAxisAngle({0.2, -0.9, 0.3}, 165)},
    {"z largest", fromAxisAngle({-0.3, 0.2, 0.9}, 170)},
    {"half turn about X", glm::dquat(0, 1, 0, 0)},
    {"half turn about Y", glm::dquat(0, 0, 1, 0)},
    {"half turn about Z", glm::dquat(0, 0, 0, 1)},
    {"identity", glm::dquat(1, 0, 0, 0)},
    // w = 1e-9: sqrt(1 + trace) would have lost all but 7 digits of w, and x, y, z divided by it.
    {"almost a half turn", glm::normalize(glm::dquat(1e-9, 0.36, -0.48, 0.8))},
};

TEST(MatrixToQuaternion, RecoversTheQuaternionWhicheverComponentIsLargest) {
    for (const ShepperdCase& c : kShepperdCases) {
        SCOPED_TRACE(c.name);
        const glm::dquat q = toQuat(toMat3(c.rotation));
        // The matrix entries carry ~2 ulps; Shepperd's divisions by >= 1/2 add a couple more.
        EXPECT_TRUE(glm::all(glm::equal(q, c.rotation, 4 * kEpsilon<double>)))
            << q.x << " " << q.y << " " << q.z << " " << q.w;
    }
}

TEST(MatrixToQuaternion, ReturnsNonNegativeW) {
    const glm::dquat negative = -fromAxisAngle({1, -1, 2}, 100);
    ASSERT_LT(negative.w, 0);
    const glm::dquat q = toQuat(toMat3(negative));
    EXPECT_GE(q.w, 0);
    EXPECT_TRUE(glm::all(glm::equal(q, -negative, 4 * kEpsilon<double>)));
}

TEST(MatrixToQuaternion, NormalizesANearlyOrthonormalMatrix) {
    const glm::dquat rotation = fromAxisAngle({2, 1, -1}, 75);
    glm::dmat3 m = toMat3(rotation) * 1.001;
    m[1][2] += 1e-4;
    const glm::dquat q = toQuat(m);
    EXPECT_NEAR(glm::length(q), 1.0, 2 * kEpsilon<double>);
    // The perturbation is 1e-3; the nearest rotation cannot move further than that.
    EXPECT_LT(test::rotationDistance(q, rotation), 1e-3);
}

TEST(MatrixToQuaternion, Mat4UsesTheUpperLeft3x3) {
    const glm::dquat rotation = fromAxisAngle({0, 1, 1}, -120);
    glm::dmat4 m = toMat4(rotation);
    m[3] = glm::dvec4(5, -6, 7, 1);  // a translation does not change the rotation
    EXPECT_EQ(toQuat(m), toQuat(toMat3(rotation)));
}

struct RotationTestCase {
    std::string name;
    glm::dmat3 matrix;
    double tolerance;
    bool expected;
};

glm::dmat3 withEntry(glm::dmat3 m, int column, int row, double value) {
    m[column][row] = value;
    return m;
}

TEST(IsRotationMatrix, AcceptsRotationsAndRejectsEverythingElse) {
    const glm::dmat3 rotation = toMat3(fromAxisAngle({1, 2, 2}, 33));
    const glm::dmat3 swapXY(0, 1, 0, 1, 0, 0, 0, 0, 1);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<RotationTestCase> cases = {
        {"identity", glm::dmat3(1.0), 0.0, true},
        {"rotation", rotation, 1e-12, true},
        {"mirror z -> -z", withEntry(glm::dmat3(1.0), 2, 2, -1), 1e-6, false},
        {"swap of two axes (det -1)", swapXY, 1e-6, false},
        {"uniform scale 1.01", rotation * 1.01, 1e-3, false},
        {"uniform scale 1.01, loose tolerance", rotation * 1.01, 0.1, true},
        {"shear", withEntry(glm::dmat3(1.0), 1, 0, 0.01), 1e-3, false},
        {"perturbed by 1e-9, tolerance 1e-8", withEntry(rotation, 0, 0, rotation[0][0] + 1e-9),
         1e-8, true},
        {"perturbed by 1e-9, tolerance 1e-10", withEntry(rotation, 0, 0, rotation[0][0] + 1e-9),
         1e-10, false},
        {"NaN entry", withEntry(glm::dmat3(1.0), 1, 1, nan), 1.0, false},
        {"zero", glm::dmat3(0.0), 0.5, false},
        {"point reflection", glm::dmat3(-1.0), 1e-6, false},
    };
    for (const RotationTestCase& c : cases)
        EXPECT_EQ(isRotationMatrix(c.matrix, c.tolerance), c.expected) << c.name;
}

}  // namespace
}  // namespace sg
