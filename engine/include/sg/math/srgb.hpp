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

inline float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

inline float linearToSrgb(float c) {
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

inline glm::vec3 srgbToLinear(const glm::vec3& srgb) {
    return {srgbToLinear(srgb.r), srgbToLinear(srgb.g), srgbToLinear(srgb.b)};
}

inline glm::vec3 linearToSrgb(const glm::vec3& linear) {
    return {linearToSrgb(linear.r), linearToSrgb(linear.g), linearToSrgb(linear.b)};
}

}  // namespace sg
