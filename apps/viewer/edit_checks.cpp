#include "edit_checks.hpp"

#include <cstdio>
#include <string>

#include "sg/core/error.hpp"
#include "sg/io/lens_limits.hpp"
#include "sg/math/angle.hpp"

namespace sg::viewer {

namespace {

std::string text(float value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", double(value));
    return buffer;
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

}  // namespace sg::viewer
