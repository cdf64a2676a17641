// sg/math/angle.hpp: angle units and wrapping.
//
// The C++ API takes and returns radians everywhere. Degrees appear only at the edges: scene files,
// `sg rotation` with "unit": "deg", and Unity-style helpers whose names say "Degrees".
// `using namespace sg::literals;` gives 90_deg, which is a float number of radians (4.4e-8 off
// pi / 2 in double: write sg::radians(90.0) where double precision matters).
//
// Pitfall: the functions below take floating-point angles only. sg::radians(90), with an int,
// does not compile, where it would give 90 * (3 / 180) = 0 in integer arithmetic.
#pragma once

#include <cmath>
#include <concepts>

namespace sg {

template <typename T>
inline constexpr T pi = T(3.141592653589793238462643383279502884L);

template <std::floating_point T>
constexpr T radians(T degrees) {
    return degrees * (pi<T> / T(180));
}

// Degrees to radians for an angle of rotation, reduced modulo 720 degrees first. The reduction
// is exact in floating point, so a huge angle keeps its rotation (7.2e17 degrees, a whole number
// of turns, gives 0), where radians() would scale its rounding by pi / 180 and turn it into noise.
// Modulo 720 and not 360, so that the half-angle quaternion keeps its sign (360 degrees is
// q = -1). Non-finite in, the same out (an infinite angle stays infinite, not NaN). unityEuler
// uses this; the edges that build a quaternion from degrees use halfAngleSinCosDegrees() below.
template <std::floating_point T>
T reducedRadians(T degrees) {
    const bool reduce = std::fabs(degrees) >= T(720) && std::isfinite(degrees);
    return radians(reduce ? std::fmod(degrees, T(720)) : degrees);
}

// The sine and cosine of half an angle, as a rotation's quaternion is made of them.
template <std::floating_point T>
struct SinCos {
    T sin;
    T cos;
};
// For radians: sin and cos of angle / 2, what toQuat() of an EulerAngles or AxisAngle uses.
template <std::floating_point T>
SinCos<T> halfAngleSinCos(T radians) {
    return {std::sin(radians / T(2)), std::cos(radians / T(2))};
}

// For an angle given in degrees, for the edges that take degrees (unityEulerToQuat,
// eulerDegreesToQuat, axisAngleDegreesToQuat). radians() would scale the angle by the rounded pi<T>
// / 180 and give sin and cos an argument of up to 4 pi rad, whose rounding costs 4 to 4.6 epsilon
// per component past 180 degrees, and turns a quarter turn's zeros into noise (cos(pi<T> / 2)
// is 4.4e-8 in float). Here the half angle (halving is exact) loses its nearest multiple of 90
// degrees first, exactly (remquo), sin and cos see at most 45 degrees, and the quarter turns only
// swap and negate them: within 1.5 epsilon per component, and multiples of 90 degrees give
// exactly 0 and +-1 (and sqrt(1/2), correctly rounded, for both at 45 degrees of half angle:
// in double, sin(pi<T> / 4) is an ulp below it). Exact for any finite angle however many
// turns it holds; NaN for a non-finite one.
template <std::floating_point T>
SinCos<T> halfAngleSinCosDegrees(T degrees) {
    int quotient = 0;  // its low bits: the quarter turns of the half angle (remquo keeps three)
    const T remainder = std::remquo(degrees / T(2), T(90), &quotient);  // in [-45, 45]
    T s = std::sin(radians(remainder)), c = std::cos(radians(remainder));
    if (std::fabs(remainder) == T(45)) {
        c = std::sqrt(T(0.5));
        s = std::copysign(c, remainder);
    }
    switch (((quotient % 4) + 4) % 4) {
        case 0:
            return {s, c};
        case 1:
            return {c, -s};
        case 2:
            return {-s, -c};
        default:
            return {-c, s};
    }
}

// The largest angle that the edges reading angles from text (scene files, `sg rotation`) accept,
// in degrees and in radians (17453292.519943297). A double holds a typed angle to within half
// the spacing of doubles there, and only its part below a turn sets the rotation: at 1e9 degrees
// doubles are 1.2e-7 degrees apart, finer than the 3e-6 degrees or so to which a float quaternion
// holds a rotation; at 1e16 degrees they are 2 degrees apart, and 1e300 degrees would give the
// identity although 10^300 is 280 degrees past a whole number of turns. Beyond the limit an angle
// has lost the digits that set its rotation, and an answer would look as exact as any other, so
// those edges refuse it.
inline constexpr double kMaxInputAngleDegrees = 1e9;
inline constexpr double kMaxInputAngleRadians = radians(kMaxInputAngleDegrees);

template <std::floating_point T>
constexpr T degrees(T radians) {
    return radians * (T(180) / pi<T>);
}

namespace detail {
// The angle minus the nearest whole number of turns, in [-pi, pi]. Up to two turns, by the
// 2 pi<T> the engine's own angles are made of, exactly (so 2 pi<T> wraps to 0, and a result of
// atan2 plus or minus 2 pi<T> comes back as it was). Beyond, by a true 2 pi, within an ulp or two:
// a remainder by the rounded 2 pi<T> would grow its error with the number of turns (0.028 rad
// at 1e6 rad in float), while sin and cos reduce their argument exactly and atan2 reads the
// angle back from them.
template <std::floating_point T>
T turnRemainder(T angle) {
    if (std::abs(angle) <= T(4) * pi<T>)
        return std::remainder(angle, T(2) * pi<T>);
    return std::atan2(std::sin(angle), std::cos(angle));
}
}  // namespace detail

// Wraps to (-pi, pi]. Exact for inputs already in range, and within an ulp or two of the true
// remainder however many turns the angle holds. NaN or infinity in, NaN out.
template <std::floating_point T>
T wrapSigned(T angle) {
    if (angle > -pi<T> && angle <= pi<T>)
        return angle;
    const T wrapped = detail::turnRemainder(angle);
    return wrapped <= -pi<T> ? wrapped + T(2) * pi<T> : wrapped;
}

// Wraps to [0, 2 pi), -0 to +0, as wrapSigned() does. Unity's eulerAngles use this range.
template <std::floating_point T>
T wrapPositive(T angle) {
    if (angle >= T(0) && angle < T(2) * pi<T>)
        return angle + T(0);  // + 0 turns -0 into 0
    T wrapped = detail::turnRemainder(angle);
    if (wrapped < T(0))
        wrapped += T(2) * pi<T>;
    // A tiny negative remainder plus 2 pi rounds to exactly 2 pi.
    return wrapped >= T(2) * pi<T> ? T(0) : wrapped + T(0);
}

// Degrees to [0, period), for any finite angle and exactly (fmod is exact, and so is a whole
// number of degrees per turn): Unity's eulerAngles range with the default period. -0 gives +0,
// and so does a remainder just below zero, which plus the period would round to the period
// itself (-1e-20 + 360 is 360). NaN for a non-finite angle.
template <std::floating_point T>
T wrapPositiveDegrees(T degrees, T period = T(360)) {
    T wrapped = std::fmod(degrees, period);
    if (wrapped < T(0))
        wrapped += period;
    return wrapped >= period ? T(0) : wrapped + T(0);  // + 0 turns -0 into 0
}

namespace literals {
constexpr float operator""_deg(long double degrees) {
    return static_cast<float>(degrees * (pi<long double> / 180.0L));
}
constexpr float operator""_deg(unsigned long long degrees) {
    return static_cast<float>(static_cast<long double>(degrees) * (pi<long double> / 180.0L));
}
}  // namespace literals

}  // namespace sg
