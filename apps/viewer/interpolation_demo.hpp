// apps/viewer/interpolation_demo.hpp: the lecture's Euler-versus-quaternion interpolation, which
// the viewer plays on the yellow and magenta cubes of simple_transform.json.
//
// Yellow interpolates Unity Euler angles linearly from (0, 180, 0) to (180, 0, 180): both ends are
// one orientation (a half turn about Y), yet halfway, at (90, 90, 90), the cube has turned
// somewhere else, because x = 90 is gimbal lock. Magenta slerps from a half turn about Y to a half
// turn about (1, 0, 1): the shortest path, at constant angular speed. At t = 0.5 both are what
// the scene file stores, so the demo starts where the file does.
#pragma once

#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace sg::viewer {

inline constexpr std::string_view kEulerCubePath = "CubeTransform/Yellow";
inline constexpr std::string_view kSlerpCubePath = "CubeTransform/Magenta";
inline constexpr glm::vec3 kEulerFromDegrees{0.0f, 180.0f, 0.0f};  // Unity (x, y, z)
inline constexpr glm::vec3 kEulerToDegrees{180.0f, 0.0f, 180.0f};
inline constexpr float kDemoStartT = 0.5f;

// Unity Euler degrees (x, y, z) at t in 0..1, linearly.
glm::vec3 eulerPathDegrees(float t);
glm::quat eulerPathRotation(float t);
// The two ends of the slerp, and the point at t.
glm::quat slerpFrom();
glm::quat slerpTo();
glm::quat slerpPathRotation(float t);

}  // namespace sg::viewer
