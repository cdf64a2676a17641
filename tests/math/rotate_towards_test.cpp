// Tests of sg::rotateTowards: a bounded turn along slerp's path, Unity's RotateTowards.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "sg/math/quaternion.hpp"
#include "support/quaternions.hpp"
#include "support/random_rotations.hpp"

namespace {

using Quat = glm::qua<double>;
using sg::test::axisAngle;
using sg::test::maxDifference;
using sg::test::rotationDistance;

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180;

TEST(RotateTowards, Table) {
    const glm::dvec3 y(0, 1, 0);
    const Quat identity = sg::quatXYZW(0.0, 0.0, 0.0, 1.0);
    const Quat quarter = axisAngle(y, 90 * kDegree);
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const struct {
        const char* name;
        Quat from, to;
        double maxAngle;
        Quat expected;
    } rows[] = {
        {"a step short of the target", identity, quarter, 30 * kDegree, axisAngle(y, 30 * kDegree)},
        {"the target given as -q: the same short way", identity, -quarter, 30 * kDegree,
         axisAngle(y, 30 * kDegree)},
        {"a step past the target stops on it", identity, quarter, 100 * kDegree, quarter},
        {"exactly the angle", identity, quarter, 90 * kDegree, quarter},
        {"-q past the target: signed as slerp's end, nearer from", identity, -quarter, inf,
         quarter},
        {"zero step", identity, quarter, 0.0, identity},
        {"negative: away from the target", identity, quarter, -30 * kDegree,
         axisAngle(y, -30 * kDegree)},
        {"negative stops half a turn from the target", axisAngle(y, -70 * kDegree), quarter,
         -30 * kDegree, axisAngle(y, -90 * kDegree)},
        {"negative at half a turn already", axisAngle(y, -90 * kDegree), quarter, -1.0,
         axisAngle(y, -90 * kDegree)},
        {"negative, from == to: no way is away", quarter, quarter, -1.0, quarter},
        {"-inf: half a turn away", identity, quarter, -inf, axisAngle(y, -90 * kDegree)},
        {"NaN: no turn", identity, quarter, nan, identity},
    };
    for (const auto& row : rows) {
        const Quat q = sg::rotateTowards(row.from, row.to, row.maxAngle);
        // 1e-15: a few roundings of a unit component.
        EXPECT_LE(maxDifference(q, row.expected), 1e-15) << row.name;
    }
}

// Constant angular speed: equal steps, then the target exactly, for random pairs.
TEST(RotateTowards, StepsAtConstantSpeedAndArrive) {
    sg::test::RandomRotations<double> random(7u);
    for (int i = 0; i < 1000; ++i) {
        const Quat from = random.next();
        const Quat to = random.next();
        const double step = random.uniform(0.01, 0.5);
        const double angle = sg::angleBetween(from, to);
        Quat q = from;
        int steps = 0;
        while (q != sg::rotateTowards(q, to, step) && steps < 400) {
            const Quat next = sg::rotateTowards(q, to, step);
            const double turned = rotationDistance(q, next);
            const double left = rotationDistance(q, to);
            // Each step turns by the step, or by what was left; 1e-12 rad is rounding.
            ASSERT_NEAR(turned, std::min(step, left), 1e-12) << "pair " << i << " step " << steps;
            q = next;
            ++steps;
        }
        EXPECT_EQ(steps, int(std::ceil(angle / step - 1e-9))) << "pair " << i;
        EXPECT_LE(rotationDistance(q, to), 1e-15) << "pair " << i;
    }
}

TEST(RotateTowards, FloatMatchesDouble) {
    sg::test::RandomRotations<double> random(11u);
    for (int i = 0; i < 1000; ++i) {
        const Quat from = random.next();
        const Quat to = random.next();
        const double step = random.uniform(-1.0, 1.0);
        const Quat d = sg::rotateTowards(from, to, step);
        const glm::quat f = sg::rotateTowards(glm::quat(from), glm::quat(to), float(step));
        // 1e-6: float's rounding of the inputs and of slerp's weights, a few ulp of 1.
        EXPECT_LE(rotationDistance(Quat(f), d), 1e-6) << i;
    }
}

}  // namespace
