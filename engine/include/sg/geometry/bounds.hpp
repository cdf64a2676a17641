// sg/geometry/bounds.hpp: axis-aligned boxes around points, for picking, framing and culling.
//
// A Bounds starts empty (min above max) and grows by add(). Adding an empty box changes nothing,
// so a sum over a scene without meshes needs no special case: test empty() at the end.
// Pitfall: a NaN or infinite point (a degenerate world matrix) makes the box non-finite, and it
// stays so; isFinite() says whether it is usable.
#pragma once

#include <limits>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace sg {

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    bool empty() const { return min.x > max.x; }
    void add(const glm::vec3& point) {
        for (int axis = 0; axis < 3; ++axis) {
            // A NaN sticks (glm::min and max would drop it), so that isFinite() reports it.
            const float v = point[axis];
            const bool nan = v != v;
            if (v < min[axis] || nan)
                min[axis] = v;
            if (v > max[axis] || nan)
                max[axis] = v;
        }
    }
    // Grows to hold `box` as `transform` (an affine matrix) places it: its eight corners, so an
    // oriented box is held whole (not tightly: a rotated cube's box is larger than the cube).
    void add(const Bounds& box, const glm::mat4& transform);
    bool isFinite() const;
};

}  // namespace sg
