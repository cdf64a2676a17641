#include "interpolation_demo.hpp"

#include <cmath>

#include "sg/math/euler.hpp"
#include "sg/math/quaternion.hpp"

namespace sg::viewer {

glm::vec3 eulerPathDegrees(float t) {
    return kEulerFromDegrees + t * (kEulerToDegrees - kEulerFromDegrees);
}

glm::quat eulerPathRotation(float t) {
    return unityEulerToQuat(eulerPathDegrees(t));
}

glm::quat slerpFrom() {
    return quatXYZW(0.0f, 1.0f, 0.0f, 0.0f);  // 180 degrees about +Y
}

glm::quat slerpTo() {
    const float h = std::sqrt(0.5f);
    return quatXYZW(h, 0.0f, h, 0.0f);  // 180 degrees about (1, 0, 1)
}

glm::quat slerpPathRotation(float t) {
    return sg::slerp(slerpFrom(), slerpTo(), t);
}

}  // namespace sg::viewer
