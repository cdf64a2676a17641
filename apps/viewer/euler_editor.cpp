#include "euler_editor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/trigonometric.hpp>

#include "edit_checks.hpp"
#include "sg/math/quaternion.hpp"

namespace sg::viewer {

namespace {

glm::vec3 unitAxis(Axis axis) {
    glm::vec3 v(0.0f);
    v[int(axis)] = 1.0f;
    return v;
}

// Whether the node still holds what edit() gave it: equal to rounding (the node normalizes what
// it is given again, which may move the last bit), or its negation (the same rotation). Any real
// turn, even a slow Spinner's in one frame, is hundreds of times larger than this.
bool sameRotation(const glm::quat& a, const glm::quat& b) {
    constexpr float kRounding = 1e-6f;
    // Every component within rounding, either way; a NaN is within nothing (std::max(0, NaN)
    // is 0, which said yes to a NaN rotation).
    const auto within = [&](float sign) {
        for (int i = 0; i < 4; ++i) {
            if (!(std::abs(a[i] - sign * b[i]) < kRounding))
                return false;
        }
        return true;
    };
    return within(1.0f) || within(-1.0f);
}

}  // namespace

glm::vec3 EulerEditor::displayedDegrees(TransformHandle node, const glm::quat& rotation,
                                        EulerConvention convention) const {
    if (valid_ && node == node_ && convention == convention_ && sameRotation(rotation, rotation_))
        return degrees_;
    return glm::degrees(toEuler(rotation, convention).angles);
}

glm::quat EulerEditor::edit(TransformHandle node, const glm::vec3& degrees,
                            EulerConvention convention) {
    // Checked first: angles that name no rotation (an infinite one) are not kept, or the boxes
    // would go on showing them over whatever the node did next.
    const glm::quat rotation = rotationFromEuler(degrees, convention);
    node_ = node;
    convention_ = convention;
    degrees_ = degrees;
    rotation_ = rotation;
    valid_ = true;
    return rotation_;
}

std::array<std::string, 3> eulerBoxLabels(EulerOrder order) {
    const std::array<Axis, 3> axes = eulerAxes(order);
    std::array<std::string, 3> labels;
    for (std::size_t i = 0; i < 3; ++i)
        labels[i] = std::string(1, "XYZ"[int(axes[i])]);
    if (isProperEuler(order)) {
        labels[0] += '1';
        labels[2] += '2';
    }
    return labels;
}

GimbalStatus gimbalStatus(const EulerAngles<float>& euler) {
    GimbalStatus status;
    status.distanceDegrees = glm::degrees(gimbalLockDistance(euler));
    // The middle angle typed in degrees lands a few float steps off its decimal value, and so do
    // radians() and pi<float>: without this, 80 (10 degrees from the lock) had no warning while
    // 100 had one, and 89.99 was near while 90.01 was locked. Four steps of the angle (or of pi,
    // for smaller angles) cover that, some 1e-4 degrees: far below what the fields show.
    const float rounding = 4.0f * std::numeric_limits<float>::epsilon() *
                           std::max(std::abs(euler.angles[1]), std::numbers::pi_v<float>);
    if (isGimbalLocked(euler, glm::radians(kGimbalLockedDegrees) + rounding)) {
        status.state = GimbalState::Locked;
    } else if (isGimbalLocked(euler, glm::radians(kNearGimbalLockDegrees) + rounding)) {
        status.state = GimbalState::Near;
    }
    return status;
}

GimbalRings gimbalRings(const EulerAngles<float>& euler) {
    const std::array<Axis, 3> sequence = eulerAxes(euler.convention.order);
    // As an intrinsic sequence, outermost gimbal first.
    std::array<Axis, 3> names = sequence;
    glm::vec3 angles = euler.angles;
    if (euler.convention.frame == EulerFrame::Extrinsic) {
        names = {sequence[2], sequence[1], sequence[0]};
        angles = {euler.angles[2], euler.angles[1], euler.angles[0]};
    }
    const glm::quat outer = glm::angleAxis(angles[0], unitAxis(names[0]));
    const glm::quat middle = outer * glm::angleAxis(angles[1], unitAxis(names[1]));
    GimbalRings rings;
    rings.names = names;
    rings.axes = {unitAxis(names[0]), sg::rotate(outer, unitAxis(names[1])),
                  sg::rotate(middle, unitAxis(names[2]))};
    return rings;
}

}  // namespace sg::viewer
