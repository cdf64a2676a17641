// sg/math/srgb.hpp: the sRGB transfer curve, between the sRGB colours scene files and colour
// pickers use and the linear values lighting (and glTF's colour factors) work in.
//
// Header-only and free of GL so that the engine (glTF export and import) and the renderer share
// one definition: a colour written by one and read by the other must come back the same.
// The curve is IEC 61966-2-1's piecewise one (a linear toe below 0.04045), not a plain gamma 2.2.
// Values outside 0..1 are passed through the same formulas (no clamping), so HDR-ish inputs stay
// monotonic; negative values follow the linear toe.
#pragma once

#include <cmath>

#include <glm/vec3.hpp>

namespace sg {

// Both evaluate in double and round once. In float, powf and the arithmetic around it rounded
// several times, and a colour exported and imported again (glTF's factors are linear) crept by an
// ulp or two on every round; rounded once, the first round trip gives values that later ones keep.
inline float srgbToLinear(double c) {
    return float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
}

inline float linearToSrgb(double c) {
    return float(c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055);
}

inline glm::vec3 srgbToLinear(const glm::vec3& srgb) {
    return {srgbToLinear(srgb.r), srgbToLinear(srgb.g), srgbToLinear(srgb.b)};
}

inline glm::vec3 linearToSrgb(const glm::vec3& linear) {
    return {linearToSrgb(linear.r), linearToSrgb(linear.g), linearToSrgb(linear.b)};
}

}  // namespace sg
