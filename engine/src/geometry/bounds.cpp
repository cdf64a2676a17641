#include "sg/geometry/bounds.hpp"

#include <cmath>

namespace sg {

void Bounds::add(const Bounds& box, const glm::mat4& transform) {
    if (box.empty())
        return;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 p((corner & 1) ? box.max.x : box.min.x,
                          (corner & 2) ? box.max.y : box.min.y,
                          (corner & 4) ? box.max.z : box.min.z);
        add(glm::vec3(transform * glm::vec4(p, 1.0f)));
    }
}

bool Bounds::isFinite() const {
    for (int axis = 0; axis < 3; ++axis) {
        if (!std::isfinite(min[axis]) || !std::isfinite(max[axis]))
            return false;
    }
    return true;
}

}  // namespace sg
