// sg/math/homogeneous.hpp: homogeneous coordinates, the lecture's (x, y, z) -> (x, y, z, 1) and
// (x / w, y / w, z / w) <- (x, y, z, w), and 4x4 matrices applied to points and directions as
// Unity's Matrix4x4.MultiplyPoint, MultiplyPoint3x4 and MultiplyVector do.
//
// Pitfall: a point has w = 1 and a direction w = 0, so a translation moves points and leaves
// directions alone. Only a projection (a bottom row other than (0, 0, 0, 1)) makes w anything
// else; for TRS matrices multiplyPoint and multiplyPoint3x4 agree.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace sg {

// (x, y, z, 1).
template <typename T>
glm::vec<4, T> toHomogeneous(const glm::vec<3, T>& point);

// (x / w, y / w, z / w). There is no such point when w is zero (a point at infinity: a direction),
// when a quotient overflows, or when a component is not finite: then the result is the origin
// and *degenerate (when given) is set to true, else false. Never returns NaN or infinity.
template <typename T>
glm::vec<3, T> fromHomogeneous(const glm::vec<4, T>& point, bool* degenerate = nullptr);

// m * (p, 1) divided by its w, projections included (Unity's MultiplyPoint). Degenerate cases as
// fromHomogeneous: a point on a perspective camera's eye plane (w = 0) gives the origin.
template <typename T>
glm::vec<3, T> multiplyPoint(const glm::mat<4, 4, T>& m, const glm::vec<3, T>& point,
                             bool* degenerate = nullptr);

// The upper 3x4 of m applied to (p, 1): the bottom row is ignored, which is right for affine
// matrices and cheaper (Unity's MultiplyPoint3x4).
template <typename T>
glm::vec<3, T> multiplyPoint3x4(const glm::mat<4, 4, T>& m, const glm::vec<3, T>& point);

// The upper 3x3 of m applied to a direction: no translation (Unity's MultiplyVector). Normals
// need the inverse transpose instead when m scales unevenly.
template <typename T>
glm::vec<3, T> multiplyVector(const glm::mat<4, 4, T>& m, const glm::vec<3, T>& direction);

}  // namespace sg
