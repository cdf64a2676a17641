#include "edit_checks.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/trigonometric.hpp>

#include "sg/core/error.hpp"
#include "sg/io/lens_limits.hpp"
#include "sg/math/angle.hpp"
#include "sg/math/axis_angle.hpp"
#include "sg/math/quaternion.hpp"

namespace sg::viewer {

namespace {

std::string text(float value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", double(value));
    return buffer;
}

std::string text(const float* values, int count) {
    std::string list;
    for (int i = 0; i < count; ++i)
        list += (i > 0 ? ", " : "") + text(values[i]);
    return "(" + list + ")";
}

}  // namespace

float cameraFovFromDegrees(float degrees) {
    const double angle = radians(double(degrees));
    if (!(degrees > 0.0f && degrees < 180.0f &&
          limits::withinAsFloats(angle, limits::kMinFieldOfView, limits::kMaxFieldOfView))) {
        throw Error(ErrorCode::InvalidArgument,
                    "camera fov " + text(degrees) +
                        " deg is outside 0..180 degrees (both excluded); kept the old one");
    }
    return float(angle);
}

float checkedLightIntensity(float intensity) {
    if (!limits::withinAsFloats(intensity, 0.0, limits::kMaxMagnitude)) {
        throw Error(ErrorCode::InvalidArgument,
                    "light intensity " + text(intensity) + " is outside 0..1e30; kept the old one");
    }
    return intensity;
}

glm::quat rotationFromQuaternion(const float xyzw[4]) {
    bool degenerate = false;
    const glm::quat q = normalize(quatXYZW(xyzw[0], xyzw[1], xyzw[2], xyzw[3]), &degenerate);
    if (degenerate) {
        throw Error(ErrorCode::InvalidArgument,
                    "quat xyzw " + text(xyzw, 4) + " is no rotation; kept the old one");
    }
    return q;
}

glm::quat rotationFromAxisAngle(const glm::vec3& axis, float degrees) {
    bool degenerate = false;
    const glm::quat q = toQuat(AxisAngle<float>{axis, radians(degrees)}, &degenerate);
    if (degenerate) {
        throw Error(ErrorCode::InvalidArgument, "axis " + text(&axis.x, 3) + ", angle " +
                                                    text(degrees) +
                                                    " deg is no rotation; kept the old one");
    }
    return q;
}

glm::quat rotationFromEuler(const glm::vec3& degrees, EulerConvention convention) {
    const glm::quat q = toQuat(EulerAngles<float>{glm::radians(degrees), convention});
    if (!(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w))) {
        const std::array<Axis, 3> axes = eulerAxes(convention.order);
        std::string label = "Euler ";
        for (const Axis axis : axes)
            label += "XYZ"[int(axis)];
        throw Error(ErrorCode::InvalidArgument,
                    label + " " + text(&degrees.x, 3) + " deg is no rotation; kept the old one");
    }
    return q;
}

void checkParameterNumbers(std::string_view name, const float* values, int count) {
    for (int i = 0; i < count; ++i) {
        if (!std::isfinite(values[i])) {
            throw Error(ErrorCode::InvalidArgument,
                        std::string(name) + " " +
                            (count == 1 ? text(values[0]) : text(values, count)) +
                            " is not a finite number; kept the old one");
        }
    }
}

}  // namespace sg::viewer
