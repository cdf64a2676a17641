// sg/math/axis_angle.hpp: axis/angle pairs and rotation vectors.
//
// AxisAngle: a unit axis and an angle in radians. RotationVector: axis * angle (radians), the
// exponential-map form; its length is the angle. Conversions from a quaternion return the
// canonical form: angle in [0, pi] (the quaternion is taken with w >= 0), and for the identity the
// axis (1, 0, 0) with angle 0.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

namespace sg {

template <typename T>
struct AxisAngle {
    glm::vec<3, T> axis{T(1), T(0), T(0)};
    T angle = T(0);
};

template <typename T>
struct RotationVector {
    glm::vec<3, T> value{T(0)};
};

// The axis need not be unit length. A zero or non-finite axis, or a non-finite angle, gives the
// identity and sets *degenerate (when given) to true; otherwise *degenerate is set to false.
template <typename T>
glm::qua<T> toQuat(const AxisAngle<T>& axisAngle, bool* degenerate = nullptr);
// The same for an angle given in degrees, computed from the degrees (halfAngleSinCosDegrees in
// angle.hpp): multiples of 90 degrees give exact quarter turns. The scene files and `sg rotation`
// use it.
template <typename T>
glm::qua<T> axisAngleDegreesToQuat(const glm::vec<3, T>& axis, T angleDegrees,
                                   bool* degenerate = nullptr);
// Accurate for tiny vectors too: sin(x)/x comes from its series where that is exact to rounding,
// so the zero vector gives exactly the identity.
template <typename T>
glm::qua<T> toQuat(const RotationVector<T>& rotationVector);

template <typename T>
AxisAngle<T> toAxisAngle(const glm::qua<T>& rotation);
template <typename T>
RotationVector<T> toRotationVector(const glm::qua<T>& rotation);

// The lecture's Rodrigues form: R = I cos(a) + axis axis^T (1 - cos(a)) + [axis]x sin(a). The
// axis is normalized first; the input toQuat reports as degenerate gives the identity.
template <typename T>
glm::mat<3, 3, T> toMat3(const AxisAngle<T>& axisAngle);

}  // namespace sg
