// Quaternions from angles given in degrees (halfAngleSinCosDegrees in sg/math/angle.hpp, and
// unityEulerToQuat, eulerDegreesToQuat, axisAngleDegreesToQuat built on it): quarter turns come
// out exact, every convention and axis-angle alike, and the rounding stays near an epsilon per
// component for any angle, against a long double reference.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "sg/math/angle.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/euler.hpp"
#include "support/euler_names.hpp"

namespace sg {
namespace {

using LongQuat = glm::qua<long double>;

using test::allConventions;

// The exact quaternion of one turn, in long double: the degrees reduced modulo 720 (exact), then
// converted. Its error, some 1e-19 relative, is a thousandth of a double epsilon.
LongQuat referenceTurn(int axis, long double degrees) {
    const long double half = std::fmod(degrees, 720.0L) * (pi<long double> / 360.0L);
    LongQuat q(std::cos(half), 0.0L, 0.0L, 0.0L);
    q[axis] = std::sin(half);  // glm::qua's [0], [1], [2] are x, y, z
    return q;
}

// Extrinsic turns (first, middle, last) about the convention's axes, in long double: the
// intrinsic order is the extrinsic one reversed, as in sg/math/euler.hpp.
template <typename T>
LongQuat referenceEuler(const glm::vec<3, T>& degrees, EulerConvention convention) {
    std::array<Axis, 3> axes = eulerAxes(convention.order);
    glm::vec<3, long double> angles(degrees);
    if (convention.frame == EulerFrame::Intrinsic) {
        std::swap(axes[0], axes[2]);
        std::swap(angles[0], angles[2]);
    }
    const auto turn = [&](int i) { return referenceTurn(int(axes[i]), angles[i]); };
    return turn(2) * turn(1) * turn(0);
}

// The largest component error, in epsilons of T, of q or -q (the same rotation).
template <typename T>
long double errorInEpsilon(const glm::qua<T>& q, const LongQuat& exact) {
    long double same = 0.0L, opposite = 0.0L;
    for (int i = 0; i < 4; ++i) {
        same = std::max(same, std::abs((long double)q[i] - exact[i]));
        opposite = std::max(opposite, std::abs((long double)q[i] + exact[i]));
    }
    return std::min(same, opposite) / std::numeric_limits<T>::epsilon();
}

// Quarter-turn quaternions have components 0, +-1/2, +-sqrt(1/2) and +-1: a zero must come out
// as exactly 0 (radians would leave 4.4e-8 of noise in float, 6e-17 in double, from the rounding
// of pi), and the others within the two roundings of a product of sqrt(1/2)s.
template <typename T>
void expectQuarterTurnQuat(const glm::qua<T>& q, const LongQuat& exact) {
    long double sign = 1.0L;  // of the exact quaternion that q is nearer to: q and -q are one turn
    for (int i = 0; i < 4; ++i) {
        if (std::abs(exact[i]) > 0.25L)
            sign = (long double)q[i] * exact[i] < 0.0L ? -1.0L : 1.0L;
    }
    for (int i = 0; i < 4; ++i) {
        const long double expected = sign * exact[i];
        if (std::abs(expected) < 1e-15L) {  // the reference has some 1e-19 of noise
            EXPECT_EQ(q[i], T(0)) << "component " << i;
        } else {
            EXPECT_LE(std::abs((long double)q[i] - expected),
                      2.0L * std::abs(expected) * std::numeric_limits<T>::epsilon())
                << "component " << i;
        }
    }
}

template <typename T>
void quarterTurnsAreExactInEveryConvention() {
    const T kQuarterTurns[] = {0, 90, 180, 270, 360, -90, -180, 450, 540, -630, 900};
    for (EulerConvention convention : allConventions()) {
        SCOPED_TRACE(test::conventionName(convention));
        for (T a : kQuarterTurns) {
            for (T b : kQuarterTurns) {
                for (T c : {T(90), T(-180), T(270)}) {
                    const glm::vec<3, T> degrees(a, b, c);
                    SCOPED_TRACE(testing::Message() << a << ", " << b << ", " << c);
                    expectQuarterTurnQuat(eulerDegreesToQuat(degrees, convention),
                                          referenceEuler(degrees, convention));
                }
            }
        }
    }
    for (T a : kQuarterTurns) {
        SCOPED_TRACE(testing::Message() << "axis-angle " << a);
        for (int axis = 0; axis < 3; ++axis) {
            glm::vec<3, T> direction(0);
            direction[axis] = T(1);
            expectQuarterTurnQuat(axisAngleDegreesToQuat(direction, a),
                                  referenceTurn(axis, (long double)a));
        }
    }
}

TEST(DegreesToQuat, QuarterTurnsAreExactInEveryConventionAndForAxisAngle) {
    quarterTurnsAreExactInEveryConvention<float>();
    quarterTurnsAreExactInEveryConvention<double>();
}

// Unity's Euler(x, y, z) is extrinsic ZXY (z, x, y).
TEST(DegreesToQuat, UnityEulerToQuatIsExtrinsicZxyOfTheDegrees) {
    const glm::dvec3 xyz(30, -45, 200);
    EXPECT_EQ(unityEulerToQuat(xyz),
              eulerDegreesToQuat(glm::dvec3(xyz.z, xyz.x, xyz.y), kUnityEuler));
}

// The learner's case: Unity's two names of one orientation read back as the same numbers. From
// radians the zeros were noise, and unityEulerDegrees gave (0, 180, 5.0e-6) in float and
// (7.0e-15, 180, 0) in double.
TEST(DegreesToQuat, Euler180_0_180ReadsBackAsExactly0_180_0) {
    EXPECT_EQ(unityEulerDegrees(unityEulerToQuat(glm::vec3(180, 0, 180))), glm::vec3(0, 180, 0));
    EXPECT_EQ(unityEulerDegrees(unityEulerToQuat(glm::dvec3(180, 0, 180))), glm::dvec3(0, 180, 0));
}

struct AngleClass {
    const char* name;
    double low, high;  // degrees drawn uniformly from [low, high)
    double step;       // 0, or a whole multiple of step
};

// Past 180 degrees radians() hands sin and cos an argument of up to 4 pi, whose rounding cost 4.0
// to 4.6 epsilon per component (measured over 1e5 samples a class, float and double); the
// reduction to at most 45 degrees of half angle keeps every class within 1.5 (1.04 to 1.47, the
// most in double). 2 epsilon leaves room for another libm's sin and cos (each within an ulp)
// below what radians gave.
constexpr long double kToleranceEpsilon = 2.0L;
const AngleClass kAngleClasses[] = {
    {"within a half turn", -180, 180, 0},
    {"a half turn to two turns", 180, 720, 0},
    {"minus two turns to a half turn", -720, -180, 0},
    {"multiples of 15 degrees", -720, 720, 15},
    {"around a million degrees", 5e5, 1.5e6, 0},
    {"around 1e9 degrees, the edges' limit", 5e8, 1e9, 0},
};

template <typename T>
void roundingStaysNearAnEpsilon() {
    std::mt19937_64 random(27);
    for (const AngleClass& c : kAngleClasses) {
        SCOPED_TRACE(c.name);
        std::uniform_real_distribution<double> uniform(c.low, c.high);
        const auto draw = [&] {
            const double d = uniform(random);
            return T(c.step > 0 ? c.step * std::round(d / c.step) : d);
        };
        const std::vector<EulerConvention> conventions = allConventions();
        long double worst = 0.0L;
        for (int sample = 0; sample < 3000; ++sample) {
            const glm::vec<3, T> degrees(draw(), draw(), draw());
            const EulerConvention convention =
                conventions[std::size_t(sample) % conventions.size()];
            worst = std::max(worst, errorInEpsilon(eulerDegreesToQuat(degrees, convention),
                                                   referenceEuler(degrees, convention)));
            worst = std::max(
                worst,
                errorInEpsilon(
                    unityEulerToQuat(degrees),
                    referenceEuler(glm::vec<3, T>(degrees.z, degrees.x, degrees.y), kUnityEuler)));
            // A unit axis, so that the reference needs no normalization of its own.
            const int axis = sample % 3;
            glm::vec<3, T> direction(0);
            direction[axis] = T(1);
            worst = std::max(worst, errorInEpsilon(axisAngleDegreesToQuat(direction, degrees.x),
                                                   referenceTurn(axis, (long double)degrees.x)));
        }
        EXPECT_LE(worst, kToleranceEpsilon);
    }
}

TEST(DegreesToQuat, RoundingStaysNearAnEpsilonPerComponentForEveryClassOfAngle) {
    static_assert(std::numeric_limits<long double>::digits >= 64,
                  "the reference needs more digits than a double");
    roundingStaysNearAnEpsilon<float>();
    roundingStaysNearAnEpsilon<double>();
}

struct HalfAngleCase {
    double degrees, sin, cos;
};

TEST(HalfAngleSinCosDegrees, QuarterTurnsSwapAndNegateExactly) {
    const double h = std::sqrt(0.5);
    const HalfAngleCase cases[] = {
        {0, 0, 1},   {90, h, h},   {180, 1, 0},   {270, h, -h},  {360, 0, -1},   {540, -1, 0},
        {720, 0, 1}, {-90, -h, h}, {-180, -1, 0}, {-360, 0, -1}, {7.2e17, 0, 1},  // a whole number
                                                                                  // of double
                                                                                  // turns, exactly
    };
    for (const HalfAngleCase& c : cases) {
        SCOPED_TRACE(c.degrees);
        const SinCos<double> half = halfAngleSinCosDegrees(c.degrees);
        EXPECT_EQ(half.sin, c.sin);
        EXPECT_EQ(half.cos, c.cos);
    }
}

TEST(HalfAngleSinCosDegrees, NonFiniteGivesNaN) {
    for (double degrees :
         {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::quiet_NaN()}) {
        const SinCos<double> half = halfAngleSinCosDegrees(degrees);
        EXPECT_TRUE(std::isnan(half.sin) && std::isnan(half.cos)) << degrees;
    }
}

}  // namespace
}  // namespace sg
