// Property tests: 10,000 random rotations through every conversion between quaternions,
// matrices, axis/angle, rotation vectors and Euler angles, for each of the 24 Euler conventions
// (as the source and as the target of an Euler-to-Euler conversion), in float and double,
// including rotations at and near gimbal lock.
//
// Errors are measured as the angle of the rotation between two results (test::rotationDistance),
// or as the largest difference of matrix entries, in multiples of the type's epsilon. Each limit
// below is about twice the worst case measured over these samples (float / double, noted next to
// it), so that a change which costs any conversion a bit of precision fails.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "sg/math/angle.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/euler.hpp"
#include "sg/math/rotation_matrix.hpp"
#include "support/epsilon.hpp"
#include "support/euler_names.hpp"
#include "support/measured.hpp"
#include "support/random_rotations.hpp"

namespace sg {
namespace {

constexpr int kSamples = 10000;  // per conversion, and per Euler convention

// Tolerances, in epsilons. A unit quaternion built from sin/cos or read from a matrix carries
// about an ulp per component, which is about 2 epsilon of rotation angle; each further product or
// conversion adds about as much again.
// toMat3 (2 roundings per entry), Shepperd (2 more), normalize. Measured 3.4 / 3.7.
constexpr double kMatrixRoundTrip = 8;
// Entries are sums of three rounded products; the dot products of columns add 3 more. 5 / 5.
constexpr double kOrthonormality = 10;
// An atan2 and a division, then sin/cos and a multiplication. 3.0 / 2.9.
constexpr double kAxisAngleRoundTrip = 6;
// As axis/angle, plus the product axis * angle and the series for sin(x)/x. 4.9 / 4.4.
constexpr double kRotationVectorRoundTrip = 10;
// Four atan2s, two hypots and two sums, then three sin/cos pairs and two quaternion products.
// 7.7 / 6.4 at random, 9.8 / 6.4 at and near the lock.
constexpr double kEulerRoundTrip = 16;
// Two extractions and two rebuilds. 10.5 / 9.4.
constexpr double kEulerCrossRoundTrip = 20;
// Entries of two matrices of one rotation built different ways. 6.5 / 6.0.
constexpr double kMatrixEntries = 12;

using sg::test::kEpsilon;

// The largest error one property has seen, in epsilons, and which sample gave it.
template <typename T>
class WorstCase {
  public:
    WorstCase(std::string what, double limitInEpsilons)
        : what_(std::move(what)), limit_(limitInEpsilons) {}

    void record(T error, int sample) {
        const double inEpsilons = static_cast<double>(error) / static_cast<double>(kEpsilon<T>);
        if (!(inEpsilons <= worst_)) {  // NaN sticks
            worst_ = inEpsilons;
            sample_ = sample;
        }
    }

    ::testing::AssertionResult withinLimit() const {
        std::ostringstream text;
        text << what_ << ": worst " << worst_ << " epsilon at sample " << sample_ << " (limit "
             << limit_ << ")";
        if (worst_ <= limit_)
            return ::testing::AssertionSuccess() << text.str();
        return ::testing::AssertionFailure() << text.str();
    }

  private:
    std::string what_;
    double limit_;
    double worst_ = 0;
    int sample_ = -1;
};

template <typename T>
T largestEntryDifference(const glm::mat<3, 3, T>& a, const glm::mat<3, 3, T>& b) {
    T largest = 0;
    for (int column = 0; column < 3; ++column) {
        for (int row = 0; row < 3; ++row)
            largest = sg::test::worseOf(largest, std::abs(a[column][row] - b[column][row]));
    }
    return largest;
}

using test::allConventions;
using test::conventionName;

// toEuler's documented ranges: first and third in [-pi, pi]; middle in [-pi/2, pi/2] (Tait-Bryan)
// or [0, pi] (proper Euler).
template <typename T>
bool inDocumentedRanges(const EulerAngles<T>& e) {
    const T p = pi<T>;
    const T middle = e.angles[1];
    const bool middleOk = isProperEuler(e.convention.order) ? (middle >= T(0) && middle <= p)
                                                            : (std::abs(middle) <= p / T(2));
    return std::abs(e.angles[0]) <= p && std::abs(e.angles[2]) <= p && middleOk;
}

template <typename T>
class ConversionProperties : public ::testing::Test {};
using FloatingPointTypes = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ConversionProperties, FloatingPointTypes);

TYPED_TEST(ConversionProperties, QuaternionMatrixQuaternion) {
    using T = TypeParam;
    test::RandomRotations<T> random(1);
    WorstCase<T> roundTrip("toQuat(toMat3(q))", kMatrixRoundTrip);
    WorstCase<T> orthonormal("toMat3(q) orthonormality", kOrthonormality);
    for (int n = 0; n < kSamples; ++n) {
        const glm::qua<T> q = random.next();
        const glm::mat<3, 3, T> m = toMat3(q);
        const glm::qua<T> back = toQuat(m);
        ASSERT_GE(back.w, T(0)) << n;
        roundTrip.record(test::rotationDistance(q, back), n);
        T worstDeviation = 0;
        for (int i = 0; i < 3; ++i) {
            worstDeviation =
                sg::test::worseOf(worstDeviation, std::abs(glm::dot(m[i], m[i]) - T(1)));
            worstDeviation =
                sg::test::worseOf(worstDeviation, std::abs(glm::dot(m[i], m[(i + 1) % 3])));
        }
        orthonormal.record(worstDeviation, n);
        ASSERT_TRUE(isRotationMatrix(m, T(kOrthonormality) * kEpsilon<T>)) << n;
    }
    EXPECT_TRUE(roundTrip.withinLimit());
    EXPECT_TRUE(orthonormal.withinLimit());
}

TYPED_TEST(ConversionProperties, AxisAngleAndRotationVector) {
    using T = TypeParam;
    test::RandomRotations<T> random(2);
    WorstCase<T> axisAngle("toQuat(toAxisAngle(q))", kAxisAngleRoundTrip);
    WorstCase<T> rotationVector("toQuat(toRotationVector(q))", kRotationVectorRoundTrip);
    WorstCase<T> matrices("toMat3(toAxisAngle(q)) vs toMat3(q)", kMatrixEntries);
    WorstCase<T> unitAxis("|axis| - 1", 2);  // one division by a rounded length. 1 / 1
    for (int n = 0; n < kSamples; ++n) {
        const glm::qua<T> q = random.next();
        const AxisAngle<T> a = toAxisAngle(q);
        ASSERT_TRUE(a.angle >= T(0) && a.angle <= pi<T>) << n << ": " << a.angle;
        unitAxis.record(std::abs(glm::length(a.axis) - T(1)), n);
        axisAngle.record(test::rotationDistance(q, toQuat(a)), n);
        matrices.record(largestEntryDifference(toMat3(a), toMat3(q)), n);

        const RotationVector<T> v = toRotationVector(q);
        // The vector is the axis scaled by the angle: its length is the angle.
        ASSERT_NEAR(glm::length(v.value), a.angle, 4 * kEpsilon<T>) << n;
        rotationVector.record(test::rotationDistance(q, toQuat(v)), n);
    }
    EXPECT_TRUE(axisAngle.withinLimit());
    EXPECT_TRUE(rotationVector.withinLimit());
    EXPECT_TRUE(matrices.withinLimit());
    EXPECT_TRUE(unitAxis.withinLimit());
}

TYPED_TEST(ConversionProperties, SmallRotationVectorsKeepTheirDigits) {
    using T = TypeParam;
    test::RandomRotations<T> random(3);
    // Relative error of the vector: the series for sin(x)/x, a sqrt and an atan2, a division and a
    // product, each half an ulp. Measured 1.8 / 1.8.
    WorstCase<T> relative("toRotationVector(toQuat(v)) relative", 4);
    for (int n = 0; n < kSamples; ++n) {
        const glm::qua<T> direction = random.next();
        const glm::vec<3, T> axis =
            glm::normalize(glm::vec<3, T>(direction.x, direction.y, direction.z));
        const T length = std::pow(T(10), random.uniform(T(-30), T(0)));
        const glm::vec<3, T> v = axis * length;
        const glm::vec<3, T> back = toRotationVector(toQuat(RotationVector<T>{v})).value;
        // Divided first: squares of the float differences near 1e-37 would underflow to 0.
        relative.record(glm::length((back - v) / length), n);
    }
    EXPECT_TRUE(relative.withinLimit());
}

TYPED_TEST(ConversionProperties, EulerRoundTripInEveryConvention) {
    using T = TypeParam;
    // The same rotations for every convention, drawn and turned into matrices once.
    test::RandomRotations<T> random(4);
    std::vector<glm::qua<T>> rotations(kSamples);
    std::vector<glm::mat<3, 3, T>> matrices(kSamples);
    for (int n = 0; n < kSamples; ++n) {
        rotations[n] = random.next();
        matrices[n] = toMat3(rotations[n]);
    }
    for (const EulerConvention& convention : allConventions()) {
        SCOPED_TRACE(conventionName(convention));
        WorstCase<T> fromQuat("toQuat(toEuler(q))", kEulerRoundTrip);
        WorstCase<T> fromMatrix("toQuat(toEuler(toMat3(q)))", kEulerRoundTrip);
        WorstCase<T> toMatrix("toMat3(toEuler(q)) vs toMat3(q)", kMatrixEntries);
        bool allInRange = true;
        for (int n = 0; n < kSamples; ++n) {
            const glm::qua<T>& q = rotations[n];
            const EulerAngles<T> e = toEuler(q, convention);
            allInRange = allInRange && e.convention == convention && inDocumentedRanges(e);
            fromQuat.record(test::rotationDistance(q, toQuat(e)), n);
            fromMatrix.record(test::rotationDistance(q, toQuat(toEuler(matrices[n], convention))),
                              n);
            toMatrix.record(largestEntryDifference(toMat3(e), matrices[n]), n);
        }
        EXPECT_TRUE(allInRange);
        EXPECT_TRUE(fromQuat.withinLimit());
        EXPECT_TRUE(fromMatrix.withinLimit());
        EXPECT_TRUE(toMatrix.withinLimit());
    }
}

TYPED_TEST(ConversionProperties, EulerToEulerAcrossAllPairsOfConventions) {
    using T = TypeParam;
    const std::vector<EulerConvention> conventions = allConventions();
    test::RandomRotations<T> random(5);
    // kSamples from each source convention, to the 24 targets in turn: each convention is the
    // source of kSamples conversions and the target of kSamples (24 x kSamples / 24), and each of
    // the 576 pairs gets kSamples / 24 (416 or 417).
    for (std::size_t a = 0; a < conventions.size(); ++a) {
        const EulerConvention from = conventions[a];
        SCOPED_TRACE("from " + conventionName(from));
        WorstCase<T> rotation("toEuler(toEuler(q, a), b) vs q", kEulerCrossRoundTrip);
        WorstCase<T> direct("toEuler(toEuler(q, a), b) vs toEuler(q, b)", kEulerCrossRoundTrip);
        for (int n = 0; n < kSamples; ++n) {
            // Shifted by the source, so that sample n of different sources meets other targets.
            const EulerConvention to = conventions[(a + std::size_t(n)) % conventions.size()];
            const glm::qua<T> q = random.next();
            const EulerAngles<T> converted = toEuler(toEuler(q, from), to);
            ASSERT_EQ(converted.convention, to);
            ASSERT_TRUE(inDocumentedRanges(converted)) << n;
            rotation.record(test::rotationDistance(q, toQuat(converted)), n);
            direct.record(test::rotationDistance(toQuat(toEuler(q, to)), toQuat(converted)), n);
        }
        EXPECT_TRUE(rotation.withinLimit());
        EXPECT_TRUE(direct.withinLimit());
    }
}

TYPED_TEST(ConversionProperties, UnityEulerDegreesAreInRangeAndRebuildTheRotation) {
    using T = TypeParam;
    test::RandomRotations<T> random(8);
    // As the Euler round trip, plus degrees <-> radians (a rounding each way, each angle).
    // Measured 10.7 / 8.6.
    WorstCase<T> rebuilt("toQuat(unityEuler(unityEulerDegrees(q)))", kEulerRoundTrip);
    for (int n = 0; n < kSamples; ++n) {
        const glm::qua<T> q = random.next();
        const glm::vec<3, T> xyz = unityEulerDegrees(q);
        for (int i = 0; i < 3; ++i)
            ASSERT_TRUE(xyz[i] >= T(0) && xyz[i] < T(360)) << n << ": " << xyz[i];
        rebuilt.record(test::rotationDistance(q, toQuat(unityEuler(xyz))), n);
    }
    EXPECT_TRUE(rebuilt.withinLimit());
}

// Away from the lock the angles themselves come back, not just the rotation. Their error grows
// as 1 / sin(distance to the lock) (the lock's ill-conditioning); scaled by that, it is a few ulps
// of pi (the angles are up to pi in size). Measured 3.5 / 3.0.
TYPED_TEST(ConversionProperties, EulerAnglesComeBackAwayFromTheLock) {
    using T = TypeParam;
    const std::vector<EulerConvention> conventions = allConventions();
    test::RandomRotations<T> random(6);
    const T p = pi<T>;
    for (const EulerConvention& convention : conventions) {
        SCOPED_TRACE(conventionName(convention));
        WorstCase<T> angles("angle error * sin(lock distance)", 8);
        const bool proper = isProperEuler(convention.order);
        for (int n = 0; n < kSamples; ++n) {
            // A middle angle at least 0.05 from the lock (and first, third inside (-pi, pi)).
            const T middle = proper ? random.uniform(T(0.05), p - T(0.05))
                                    : random.uniform(-p / 2 + T(0.05), p / 2 - T(0.05));
            const T margin = T(1e-3);  // keeps the first and third away from the +-pi seam
            const EulerAngles<T> e{{random.uniform(-p + margin, p - margin), middle,
                                    random.uniform(-p + margin, p - margin)},
                                   convention};
            const EulerAngles<T> back = toEuler(toQuat(e), convention);
            const T conditioning = std::sin(gimbalLockDistance(e));
            T worst = 0;
            for (int i = 0; i < 3; ++i)
                worst =
                    sg::test::worseOf(worst, std::abs(wrapSigned(back.angles[i] - e.angles[i])));
            angles.record(worst * conditioning, n);
        }
        EXPECT_TRUE(angles.withinLimit());
    }
}

TYPED_TEST(ConversionProperties, RotationsAtAndNearTheLockRebuildExactly) {
    using T = TypeParam;
    const std::vector<EulerConvention> conventions = allConventions();
    const T p = pi<T>;
    for (const EulerConvention& convention : conventions) {
        SCOPED_TRACE(conventionName(convention));
        const bool proper = isProperEuler(convention.order);
        test::RandomRotations<T> random(7);
        WorstCase<T> fromQuat("near lock: toQuat(toEuler(q))", kEulerRoundTrip);
        WorstCase<T> fromMatrix("near lock: toQuat(toEuler(toMat3(q)))", kEulerRoundTrip);
        // 1e-9 .. 1e-3 from the singular value (in float the smallest round to it exactly),
        // on both sides of both singular values, and exactly at them.
        for (int n = 0; n < kSamples; ++n) {
            const T singular = proper ? (n % 2 ? p : T(0)) : (n % 2 ? p / 2 : -p / 2);
            const T side = (n / 2) % 2 ? T(1) : T(-1);
            const T offset = n % 8 < 4 ? std::pow(T(10), random.uniform(T(-9), T(-3))) : T(0);
            const EulerAngles<T> e{
                {random.uniform(-p, p), singular + side * offset, random.uniform(-p, p)},
                convention};
            const glm::qua<T> q = toQuat(e);
            const EulerAngles<T> back = toEuler(q, convention);
            ASSERT_TRUE(inDocumentedRanges(back)) << n;
            if (offset == T(0)) {
                ASSERT_EQ(back.angles[2], T(0)) << n;  // at the lock the third angle is 0
            }
            fromQuat.record(test::rotationDistance(q, toQuat(back)), n);
            fromMatrix.record(test::rotationDistance(q, toQuat(toEuler(toMat3(q), convention))), n);
        }
        EXPECT_TRUE(fromQuat.withinLimit());
        EXPECT_TRUE(fromMatrix.withinLimit());
    }
}

}  // namespace
}  // namespace sg
