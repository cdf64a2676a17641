// apps/viewer/edit_checks.hpp: the inspector's checks of numbers typed or dragged into a camera,
// a light or a rotation, before they reach the scene. Dear ImGui's range on a drag field only
// limits dragging: a typed 0 or 1e39 gets through, and the scene could no longer be drawn. Each
// check takes the ranges the scene-file loader takes (sg/io/lens_limits.hpp), so an edited value is
// one a scene file may hold, and throws InvalidArgument (the inspector's tryEdit puts the message
// in the status bar and leaves the value as it was).
#pragma once

#include <string_view>

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

#include "sg/math/euler.hpp"

namespace sg::viewer {

// The camera's vertical field of view from degrees: strictly between 0 and 180 (and not so
// close to either that the projection overflows), in radians.
float cameraFovFromDegrees(float degrees);

// A directional light's intensity: 0 up to 1e30.
float checkedLightIntensity(float intensity);

// The rotation a quaternion (x, y, z, w) typed into the inspector names, normalized; refused when
// it names none: all zero (w typed 0 on the identity), or not finite. Such an edit used to be
// dropped without a word.
glm::quat rotationFromQuaternion(const float xyzw[4]);
// Likewise for an axis (any length) and an angle in degrees: refused for a zero or non-finite
// axis, or an angle that is not finite.
glm::quat rotationFromAxisAngle(const glm::vec3& axis, float degrees);
// Likewise for Euler angles in degrees, in the convention's axis order (the inspector's Euler
// boxes): refused when an angle is not finite (a typed 1e39 reaches the box as infinity). The
// engine refused the NaN rotation such angles make, but named the NaN, not what was typed.
glm::quat rotationFromEuler(const glm::vec3& degrees, EulerConvention convention);

// A behaviour's number or vector parameter as typed (`count` numbers, 1 or 3), named `name`:
// refused when a number is not finite, as a scene file refuses a number beyond float's range,
// rather than taken and refused by the behaviour's next step, which paused the scene (a Spinner's
// speed typed as 1e39, on Play).
void checkParameterNumbers(std::string_view name, const float* values, int count);

}  // namespace sg::viewer
