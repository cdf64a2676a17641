// The examples of docs/math.md, run as written, with what the page says they give.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "sg/math/angle.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/euler.hpp"
#include "sg/math/homogeneous.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/math/rotation_matrix.hpp"

namespace {

TEST(MathPage, Converting) {
    using namespace sg;
    // Unity's Quaternion.Euler(30, 60, 45): extrinsic ZXY (45, 30, 60) degrees, R = Ry * Rx * Rz.
    glm::dquat q = toQuat(unityEuler(glm::dvec3(30, 60, 45)));
    const glm::dmat3 r =
        rotationY(radians(60.0)) * rotationX(radians(30.0)) * rotationZ(radians(45.0));
    EXPECT_LE(angleBetween(q, toQuat(r)), 1e-15);
    // The same orientation as intrinsic ZYZ angles, as a matrix, as axis/angle.
    EulerAngles<double> zyz = toEuler(q, {EulerOrder::ZYZ, EulerFrame::Intrinsic});
    EXPECT_LE(angleBetween(toQuat(zyz), q), 1e-15);
    glm::dmat3 m = toMat3(q);
    EXPECT_LE(angleBetween(toQuat(m), q), 1e-15);
    AxisAngle<double> aa = toAxisAngle(q);  // angle in [0, pi]
    EXPECT_GE(aa.angle, 0.0);
    EXPECT_LE(aa.angle, pi<double>);
    EXPECT_LE(angleBetween(toQuat(aa), q), 1e-15);
    // Gimbal lock: the middle angle at its singular value. toEuler then sets the third angle to 0.
    EXPECT_FALSE(isGimbalLocked(zyz, 1e-6));
    const EulerConvention intrinsicZYZ{EulerOrder::ZYZ, EulerFrame::Intrinsic};
    const EulerAngles<double> locked =
        toEuler(toQuat(EulerAngles<double>{{0.3, 0.0, 0.2}, intrinsicZYZ}), intrinsicZYZ);
    EXPECT_TRUE(isGimbalLocked(locked, 1e-6));
    EXPECT_EQ(locked.angles[2], 0.0);
}

TEST(MathPage, HomogeneousCoordinates) {
    glm::dmat4 projection = glm::perspective(sg::radians(90.0), 1.0, 1.0, 100.0);
    glm::dvec3 ndc = sg::multiplyPoint(projection, glm::dvec3(1, 0, -4));  // (0.25, 0, 0.515...)
    EXPECT_DOUBLE_EQ(ndc.x, 0.25);
    EXPECT_EQ(ndc.y, 0.0);
    EXPECT_NEAR(ndc.z, 17.0 / 33.0, 1e-15);  // (101 * 4 - 200) / (99 * 4)
    bool none = false;
    EXPECT_EQ(sg::multiplyPoint(projection, glm::dvec3(1, 1, 0), &none), glm::dvec3(0));
    EXPECT_TRUE(none);  // w = 0: the origin, none = true
}

}  // namespace
