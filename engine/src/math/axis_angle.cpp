#include "sg/math/axis_angle.hpp"

#include <cmath>
#include <limits>

#include "math/matrix_rows.hpp"
#include "math/stable_length.hpp"
#include "sg/math/angle.hpp"

namespace sg {

namespace {

// sin(h) / h. Below the cutoff the series 1 - h^2/6 is exact to half an ulp (the next term,
// h^4/120, is below epsilon / 2 there) and, unlike the quotient, also works for h == 0.
template <typename T>
T sinOverX(T h) {
    static const T kSeriesCutoff = std::sqrt(std::sqrt(std::numeric_limits<T>::epsilon()));
    if (std::abs(h) < kSeriesCutoff)
        return T(1) - h * h / T(6);
    return std::sin(h) / h;
}

template <typename T>
glm::qua<T> identityQuat() {
    return glm::qua<T>(T(1), T(0), T(0), T(0));  // (w, x, y, z)
}

// The turn about `axis` whose half angle halfOf(angle) gives the sine and cosine of, in its unit.
template <typename T, typename HalfAngle>
glm::qua<T> axisTurn(const glm::vec<3, T>& axis, T angle, bool* degenerate, HalfAngle halfOf) {
    const bool unusable = !detail::hasDirection(axis) || !std::isfinite(angle);
    if (degenerate)
        *degenerate = unusable;
    if (unusable)
        return identityQuat<T>();
    const SinCos<T> half = halfOf(angle);
    // The unit axis first: sin / |axis| overflows for a subnormal axis, and |axis| for a huge one.
    const glm::vec<3, T> v = detail::stableUnit(axis) * half.sin;
    return glm::qua<T>(half.cos, v.x, v.y, v.z);
}

}  // namespace

template <typename T>
glm::qua<T> toQuat(const AxisAngle<T>& axisAngle, bool* degenerate) {
    return axisTurn(axisAngle.axis, axisAngle.angle, degenerate, halfAngleSinCos<T>);
}

template <typename T>
glm::qua<T> axisAngleDegreesToQuat(const glm::vec<3, T>& axis, T angleDegrees, bool* degenerate) {
    return axisTurn(axis, angleDegrees, degenerate, halfAngleSinCosDegrees<T>);
}

template <typename T>
glm::qua<T> toQuat(const RotationVector<T>& rotationVector) {
    const T angle = detail::stableLength(rotationVector.value);
    if (std::isinf(angle) && detail::hasDirection(rotationVector.value)) {
        // Finite, but too long for its length to be a T: the half angle still is one (halving
        // a huge value is exact).
        const T half = detail::stableLength(rotationVector.value * T(0.5));
        const glm::vec<3, T> v = detail::stableUnit(rotationVector.value) * std::sin(half);
        return glm::qua<T>(std::cos(half), v.x, v.y, v.z);
    }
    const T half = angle / T(2);
    // v / |v| * sin(|v| / 2) without the division by |v|, which is 0 for the identity.
    const glm::vec<3, T> v = rotationVector.value * (sinOverX(half) / T(2));
    return glm::qua<T>(std::cos(half), v.x, v.y, v.z);
}

template <typename T>
AxisAngle<T> toAxisAngle(const glm::qua<T>& rotation) {
    // q and -q are the same rotation; the one with w >= 0 turns by at most pi.
    const T sign = rotation.w < T(0) ? T(-1) : T(1);
    const glm::vec<3, T> v = sign * glm::vec<3, T>(rotation.x, rotation.y, rotation.z);
    const T sinHalf = detail::stableLength(v);  // |q| sin(angle / 2)
    if (sinHalf == T(0))
        return AxisAngle<T>{};
    // atan2 instead of the lecture's 2 acos(w): accurate for every angle (acos loses half the
    // digits near w = 1) and correct for a q that is not exactly unit. A finite q whose vector
    // part's length overflows keeps its axis (v / infinity would be 0), and one whose length is
    // subnormal gets a unit axis (5e-324 * sqrt(2) rounds to 5e-324: (0, 1, 1) from v / |v|).
    const bool outOfRange = std::isinf(sinHalf) || sinHalf < std::numeric_limits<T>::min();
    const glm::vec<3, T> axis =
        outOfRange && detail::hasDirection(v) ? detail::stableUnit(v) : v / sinHalf;
    return AxisAngle<T>{axis, T(2) * std::atan2(sinHalf, sign * rotation.w)};
}

template <typename T>
RotationVector<T> toRotationVector(const glm::qua<T>& rotation) {
    const AxisAngle<T> axisAngle = toAxisAngle(rotation);
    return RotationVector<T>{axisAngle.axis * axisAngle.angle};
}

template <typename T>
glm::mat<3, 3, T> toMat3(const AxisAngle<T>& axisAngle) {
    if (!detail::hasDirection(axisAngle.axis) || !std::isfinite(axisAngle.angle))
        return glm::mat<3, 3, T>(T(1));
    const glm::vec<3, T> a = detail::stableUnit(axisAngle.axis);
    const T c = std::cos(axisAngle.angle), s = std::sin(axisAngle.angle);
    // 1 - cos computed as 2 sin^2(angle / 2): the same number without the cancellation that
    // leaves small angles with no correct digits in the symmetric part.
    const T sinHalf = std::sin(axisAngle.angle / T(2));
    const T k = T(2) * sinHalf * sinHalf;
    return detail::matrixFromRows<T>(c + a.x * a.x * k, a.x * a.y * k - a.z * s,
                                     a.x * a.z * k + a.y * s,  //
                                     a.x * a.y * k + a.z * s, c + a.y * a.y * k,
                                     a.y * a.z * k - a.x * s,  //
                                     a.x * a.z * k - a.y * s, a.y * a.z * k + a.x * s,
                                     c + a.z * a.z * k);
}

#define SG_INSTANTIATE_AXIS_ANGLE(T)                                                 \
    template glm::qua<T> toQuat<T>(const AxisAngle<T>&, bool*);                      \
    template glm::qua<T> axisAngleDegreesToQuat<T>(const glm::vec<3, T>&, T, bool*); \
    template glm::qua<T> toQuat<T>(const RotationVector<T>&);                        \
    template AxisAngle<T> toAxisAngle<T>(const glm::qua<T>&);                        \
    template RotationVector<T> toRotationVector<T>(const glm::qua<T>&);              \
    template glm::mat<3, 3, T> toMat3<T>(const AxisAngle<T>&);
SG_INSTANTIATE_AXIS_ANGLE(float)
SG_INSTANTIATE_AXIS_ANGLE(double)
#undef SG_INSTANTIATE_AXIS_ANGLE

}  // namespace sg
