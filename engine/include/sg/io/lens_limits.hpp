// sg/io/lens_limits.hpp: the ranges sg holds camera and light numbers to wherever they enter or
// leave a file (the glTF validator, the scene-file loader, the glTF exporter) or an editor (the
// viewer's inspector). They are the ones the validator has always taken from glTF files, so a
// scene file that loads exports to a glTF file that loads, and each range keeps a projection
// matrix within float's range.
#pragma once

#include <numbers>

namespace sg::limits {

inline constexpr double kMinFieldOfView = 1e-6;  // radians
inline constexpr double kMaxFieldOfView = std::numbers::pi - kMinFieldOfView;
inline constexpr double kMinPerspectiveNear = 1e-30;
inline constexpr double kMinOrthographicMagnitude = 1e-30;  // |xmag|, |ymag|: 2 / them fits
// Near and far planes, orthographic half sizes, light ranges and intensities.
inline constexpr double kMaxMagnitude = 1e30;
inline constexpr double kMinFarOverNear = 1.0 + 1e-6;  // perspective
inline constexpr double kMinAspect = 1e-6;
inline constexpr double kMaxAspect = 1e6;

// low <= value <= high for the floats the three round to: a float limit of 1e30 is 1.00000002e30,
// and a float value's shortest text (as the exporter writes it) reads back within the double one.
inline bool withinAsFloats(double value, double low, double high) {
    const float v = float(value);
    return v >= float(low) && v <= float(high);
}

// An orthographic camera's far plane must be beyond this.
inline double minOrthographicFar(double zNear) {
    return zNear + (zNear * 1e-6 > 1e-30 ? zNear * 1e-6 : 1e-30);
}

}  // namespace sg::limits
