#include "sg/math/euler.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "sg/core/ascii_case.hpp"
#include "sg/core/error.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/rotation_matrix.hpp"

namespace sg {

namespace {

struct OrderInfo {
    std::string_view name;
    std::array<Axis, 3> axes;
};

// Indexed by EulerOrder.
constexpr std::array<OrderInfo, 12> kOrders = {{
    {"XYZ", {Axis::X, Axis::Y, Axis::Z}},
    {"XZY", {Axis::X, Axis::Z, Axis::Y}},
    {"YXZ", {Axis::Y, Axis::X, Axis::Z}},
    {"YZX", {Axis::Y, Axis::Z, Axis::X}},
    {"ZXY", {Axis::Z, Axis::X, Axis::Y}},
    {"ZYX", {Axis::Z, Axis::Y, Axis::X}},
    {"XYX", {Axis::X, Axis::Y, Axis::X}},
    {"XZX", {Axis::X, Axis::Z, Axis::X}},
    {"YXY", {Axis::Y, Axis::X, Axis::Y}},
    {"YZY", {Axis::Y, Axis::Z, Axis::Y}},
    {"ZXZ", {Axis::Z, Axis::X, Axis::Z}},
    {"ZYZ", {Axis::Z, Axis::Y, Axis::Z}},
}};

const OrderInfo& orderInfo(EulerOrder order, const char* caller) {
    const auto index = static_cast<std::size_t>(order);
    if (index >= kOrders.size()) {
        throw Error(ErrorCode::InvalidArgument, std::string(caller) + ": EulerOrder value " +
                                                    std::to_string(index) +
                                                    " is not one of the 12 orders");
    }
    return kOrders[index];
}

int axisIndex(Axis axis) {
    return static_cast<int>(axis);
}

// Everything below works on fixed-axis turns, first turn first: intrinsic ijk (a, b, c) is the
// same rotation as extrinsic kji (c, b, a).
std::array<Axis, 3> extrinsicAxes(EulerConvention convention) {
    std::array<Axis, 3> axes = eulerAxes(convention.order);
    if (convention.frame == EulerFrame::Intrinsic)
        std::swap(axes[0], axes[2]);
    return axes;
}

template <typename T>
struct ExtrinsicTurns {
    std::array<Axis, 3> axes;
    glm::vec<3, T> angles;
};

template <typename T>
ExtrinsicTurns<T> extrinsicTurns(const EulerAngles<T>& euler) {
    ExtrinsicTurns<T> turns{extrinsicAxes(euler.convention), euler.angles};
    if (euler.convention.frame == EulerFrame::Intrinsic)
        std::swap(turns.angles[0], turns.angles[2]);
    return turns;
}

// The turn about one axis whose half angle has sine s and cosine c.
template <typename T>
glm::qua<T> elementaryQuat(Axis axis, SinCos<T> half) {
    const T c = half.cos, s = half.sin;
    switch (axis) {
        case Axis::X:
            return glm::qua<T>(c, s, T(0), T(0));  // (w, x, y, z)
        case Axis::Y:
            return glm::qua<T>(c, T(0), s, T(0));
        default:  // Axis::Z; the axes come from kOrders
            return glm::qua<T>(c, T(0), T(0), s);
    }
}

// The product of the three turns, last turn on the left; `half` gives each angle's half-angle
// sine and cosine, in its unit.
template <typename T, typename HalfAngle>
glm::qua<T> turnsQuat(const ExtrinsicTurns<T>& turns, HalfAngle half) {
    return elementaryQuat(turns.axes[2], half(turns.angles[2])) *
           elementaryQuat(turns.axes[1], half(turns.angles[1])) *
           elementaryQuat(turns.axes[0], half(turns.angles[0]));
}

}  // namespace

std::array<Axis, 3> eulerAxes(EulerOrder order) {
    return orderInfo(order, "eulerAxes()").axes;
}

bool isProperEuler(EulerOrder order) {
    const std::array<Axis, 3>& axes = orderInfo(order, "isProperEuler()").axes;
    return axes[0] == axes[2];
}

std::string_view eulerOrderName(EulerOrder order) {
    return orderInfo(order, "eulerOrderName()").name;
}

std::string_view eulerFrameName(EulerFrame frame) {
    switch (frame) {
        case EulerFrame::Extrinsic:
            return "extrinsic";
        case EulerFrame::Intrinsic:
            return "intrinsic";
    }
    throw Error(ErrorCode::InvalidArgument, "eulerFrameName(): EulerFrame value " +
                                                std::to_string(static_cast<int>(frame)) +
                                                " is neither extrinsic nor intrinsic");
}

std::optional<EulerOrder> parseEulerOrder(std::string_view name) {
    for (EulerOrder order : kAllEulerOrders) {
        if (equalsIgnoringAsciiCase(name, eulerOrderName(order)))
            return order;
    }
    return std::nullopt;
}

std::optional<EulerFrame> parseEulerFrame(std::string_view name) {
    for (EulerFrame frame : {EulerFrame::Extrinsic, EulerFrame::Intrinsic}) {
        if (equalsIgnoringAsciiCase(name, eulerFrameName(frame)))
            return frame;
    }
    return std::nullopt;
}

template <typename T>
EulerAngles<T> unityEuler(const glm::vec<3, T>& xyzDegrees) {
    return EulerAngles<T>{
        {reducedRadians(xyzDegrees.z), reducedRadians(xyzDegrees.x), reducedRadians(xyzDegrees.y)},
        kUnityEuler};
}

template <typename T>
glm::vec<3, T> unityEulerDegrees(const glm::qua<T>& rotation) {
    // Wrapping after the conversion to degrees: a radian angle just below 2 pi can round to
    // exactly 360 degrees.
    const auto positiveDegrees = [](T signedRadians) {
        return wrapPositiveDegrees(degrees(signedRadians));
    };
    const glm::vec<3, T> zxy = toEuler(rotation, kUnityEuler).angles;
    return {positiveDegrees(zxy[1]), positiveDegrees(zxy[2]), positiveDegrees(zxy[0])};
}

template <typename T>
glm::qua<T> unityEulerToQuat(const glm::vec<3, T>& xyzDegrees) {
    return eulerDegreesToQuat(glm::vec<3, T>(xyzDegrees.z, xyzDegrees.x, xyzDegrees.y),
                              kUnityEuler);
}

template <typename T>
glm::qua<T> eulerDegreesToQuat(const glm::vec<3, T>& degrees, EulerConvention convention) {
    return turnsQuat(extrinsicTurns(EulerAngles<T>{degrees, convention}),
                     halfAngleSinCosDegrees<T>);
}

template <typename T>
glm::qua<T> toQuat(const EulerAngles<T>& euler) {
    return turnsQuat(extrinsicTurns(euler), halfAngleSinCos<T>);
}

template <typename T>
glm::mat<3, 3, T> toMat3(const EulerAngles<T>& euler) {
    const ExtrinsicTurns<T> turns = extrinsicTurns(euler);
    return rotationAbout(turns.axes[2], turns.angles[2]) *
           rotationAbout(turns.axes[1], turns.angles[1]) *
           rotationAbout(turns.axes[0], turns.angles[0]);
}

// Bernardes and Viollet (2022), "Quaternion to Euler angles conversion: a direct, general and
// computationally efficient method", for extrinsic turns i, j, k (intrinsic ones are reversed
// first). For proper orders (k == i) the quaternion is
//   (a, b, c, d) = (w, q_i, q_j, e q_m) = (cos(B/2) cos(P), cos(B/2) sin(P),
//                                          sin(B/2) cos(M), sin(B/2) sin(M)),
// m the remaining axis, e the sign of the permutation (i, j, m), B the middle angle,
// P = (first + third) / 2 and M = (third - first) / 2. A Tait-Bryan order becomes the proper
// order i, j, i after a quarter turn about j, which only mixes the components (and shifts B by
// pi/2, flips the third angle by e). Every angle comes from an atan2: no asin or acos of a number
// near 1 (which loses half the digits near the lock), no division by a small number, and one code
// path for all 24 conventions.
//
// For Tait-Bryan orders near the identity the method subtracts nearly equal angles, and a small
// angle that the quaternion holds to all its digits came back with an error of an ulp of pi / 2
// (in float, Unity's Euler (0.001, 0, 0) degrees read back as 0.000997, and a first angle of
// 1.7e-8 next to a third of 2.8 as 1.2e-7): the middle angle B - pi / 2, and the first and third,
// P -+ M, where one is small and the other is not. So while the middle angle is within 37 degrees
// of 0 (S and C within a factor of 2) it is 2 atan2(S - C, S + C), with S = |(c, d)|,
// C = |(a, b)| and S^2 - C^2 = 4 (w q_j - e q_i q_k) from the components, and the first and
// third come from the angle-sum formulas P -+ M = atan2(bc -+ ad, ac +- bd), each product
// expanded in the components. Those lose digits as 1 / (S C) towards the lock, where P and M keep
// the rotation rebuilt from the angles accurate, so there, and for proper orders (whose small
// angles next to large ones are as ill-conditioned as P -+ M makes them), the method is used as
// it is.
template <typename T>
EulerAngles<T> toEuler(const glm::qua<T>& rotation, EulerConvention convention) {
    if (rotation == glm::qua<T>(T(0), T(0), T(0), T(0)))  // the identity, as toMat3() reads it
        return toEuler(glm::qua<T>(T(1), T(0), T(0), T(0)), convention);
    const bool intrinsic = convention.frame == EulerFrame::Intrinsic;
    const std::array<Axis, 3> axes = extrinsicAxes(convention);
    const bool proper = axes[0] == axes[2];
    const int i = axisIndex(axes[0]), j = axisIndex(axes[1]);
    const int k = proper ? 3 - i - j : axisIndex(axes[2]);
    const T e = (j - i + 3) % 3 == 1 ? T(1) : T(-1);  // +1 for XYZ, YZX, ZXY

    // Scaled by a power of two (exactly) to a largest component in [1, 2): the angles do not
    // depend on the scale, and neither the sums below nor the products of two components can
    // overflow, or underflow where they matter. A non-finite q is left as it is.
    const T largest = std::max(
        {std::abs(rotation.x), std::abs(rotation.y), std::abs(rotation.z), std::abs(rotation.w)});
    // (ldexp per component: 2^-exponent alone overflows for a subnormal largest component.)
    const int exponent = std::isfinite(largest) ? std::ilogb(largest) : 0;
    const auto scaled = [exponent](T component) { return std::ldexp(component, -exponent); };
    const std::array<T, 3> v = {scaled(rotation.x), scaled(rotation.y), scaled(rotation.z)};
    const T w = scaled(rotation.w);
    const T a = proper ? w : w - v[j];
    const T b = proper ? v[i] : v[i] + e * v[k];
    const T c = proper ? v[j] : v[j] + w;
    const T d = proper ? e * v[k] : e * v[k] - v[i];

    const T cosPart = std::hypot(a, b), sinPart = std::hypot(c, d);
    T first, middle = T(0), third;
    const bool nearIdentity = !proper && cosPart <= T(2) * sinPart && sinPart <= T(2) * cosPart;
    if (nearIdentity) {
        // Within 37 degrees of the identity's middle angle, far from the lock. 2 (w q_i + e q_j
        // q_k) = bc - ad and w^2 - q_i^2 - q_j^2 + q_k^2 = ac + bd, for the first angle; bc + ad
        // and ac - bd for the third.
        const T ek = e * v[k];
        const std::array<T, 4> sums = {
            T(2) * (w * v[i] + v[j] * ek), (w * w - v[i] * v[i]) - (v[j] * v[j] - v[k] * v[k]),
            T(2) * (v[i] * v[j] + w * ek), (w * w + v[i] * v[i]) - (v[j] * v[j] + v[k] * v[k])};
        first = std::atan2(sums[0], sums[1]);
        third = std::atan2(sums[2], sums[3]);
    } else {
        const T halfSum = std::atan2(b, a), halfDiff = std::atan2(d, c);
        middle = T(2) * std::atan2(sinPart, cosPart);  // in [0, pi]
        // The distance to a singular middle angle, each computed directly (pi - middle would lose
        // the digits that matter here).
        const bool nearZero = middle <= pi<T> / T(2);
        const T lockDistance = nearZero ? middle : T(2) * std::atan2(cosPart, sinPart);
        if (lockDistance <= gimbalLockEpsilon<T>()) {
            // Only P (near 0) or M (near pi) is defined. The third angle of the sequence as the
            // user reads it is 0: for intrinsic turns that is the first extrinsic one.
            middle = nearZero ? T(0) : pi<T>;
            const T turn =
                nearZero ? T(2) * halfSum : T(2) * halfDiff;  // first + third, third - first
            first = intrinsic ? T(0) : (nearZero ? turn : -turn);
            third = intrinsic ? turn : T(0);
        } else {
            first = halfSum - halfDiff;
            third = halfSum + halfDiff;
        }
    }
    if (!proper) {
        third *= e;
        // B - pi / 2 = 2 (atan2(S, C) - pi / 4) = 2 atan2(S - C, S + C), S - C from the components:
        // near 0 only, where it keeps a small angle's digits; further out B - pi / 2 is as exact
        // and the products would cost an ulp or so (2.6 against 1.4 eps in float near the lock).
        const T sum = sinPart + cosPart;
        middle = nearIdentity
                     ? T(2) * std::atan2(T(4) * ((w / sum) * v[j] - (e * v[i] / sum) * v[k]), sum)
                     : middle - pi<T> / T(2);
    }
    first = wrapSigned(first);
    third = wrapSigned(third);
    const glm::vec<3, T> angles =
        intrinsic ? glm::vec<3, T>(third, middle, first) : glm::vec<3, T>(first, middle, third);
    return EulerAngles<T>{angles, convention};
}

template <typename T>
EulerAngles<T> toEuler(const glm::mat<3, 3, T>& rotation, EulerConvention convention) {
    return toEuler(toQuat(rotation), convention);
}

template <typename T>
EulerAngles<T> toEuler(const EulerAngles<T>& euler, EulerConvention convention) {
    return toEuler(toQuat(euler), convention);
}

template <typename T>
T gimbalLockDistance(const EulerAngles<T>& euler) {
    // remainder() is exact, so an angle at its singular value (a multiple of pi<T> / 2, what
    // toEuler() returns at a lock) gives exactly 0. wrapSigned() first: for an angle many turns
    // out the rounding of pi<T> would grow with the number of half turns.
    const T offset = std::abs(std::remainder(wrapSigned(euler.angles[1]), pi<T>));  // [0, pi/2]
    return isProperEuler(euler.convention.order) ? offset : pi<T> / T(2) - offset;
}

template <typename T>
bool isGimbalLocked(const EulerAngles<T>& euler, T tolerance) {
    return gimbalLockDistance(euler) <= tolerance;
}

template <typename T>
EulerAngles<T> wrap(const EulerAngles<T>& euler, AngleRange range) {
    EulerAngles<T> wrapped = euler;
    for (int i = 0; i < 3; ++i) {
        wrapped.angles[i] = range == AngleRange::Positive ? wrapPositive(euler.angles[i])
                                                          : wrapSigned(euler.angles[i]);
    }
    return wrapped;
}

#define SG_INSTANTIATE_EULER(T)                                                         \
    template EulerAngles<T> unityEuler<T>(const glm::vec<3, T>&);                       \
    template glm::vec<3, T> unityEulerDegrees<T>(const glm::qua<T>&);                   \
    template glm::qua<T> unityEulerToQuat<T>(const glm::vec<3, T>&);                    \
    template glm::qua<T> eulerDegreesToQuat<T>(const glm::vec<3, T>&, EulerConvention); \
    template glm::qua<T> toQuat<T>(const EulerAngles<T>&);                              \
    template glm::mat<3, 3, T> toMat3<T>(const EulerAngles<T>&);                        \
    template EulerAngles<T> toEuler<T>(const glm::qua<T>&, EulerConvention);            \
    template EulerAngles<T> toEuler<T>(const glm::mat<3, 3, T>&, EulerConvention);      \
    template EulerAngles<T> toEuler<T>(const EulerAngles<T>&, EulerConvention);         \
    template T gimbalLockDistance<T>(const EulerAngles<T>&);                            \
    template bool isGimbalLocked<T>(const EulerAngles<T>&, T);                          \
    template EulerAngles<T> wrap<T>(const EulerAngles<T>&, AngleRange);
SG_INSTANTIATE_EULER(float)
SG_INSTANTIATE_EULER(double)
#undef SG_INSTANTIATE_EULER

}  // namespace sg
