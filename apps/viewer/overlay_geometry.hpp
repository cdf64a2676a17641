// apps/viewer/overlay_geometry.hpp: 3D lines for the overlays (grid, axes, gimbal rings), clipped
// and projected to the screen, where the UI draws them on top of the rendered frame.
//
// The overlays are drawn as 2D lines by the UI layer rather than as meshes by the renderer: they
// need no depth, no lighting and no GPU state of their own, they stay one pixel wide at any
// distance, and they show in wireframe and shaded views alike. A segment that passes behind the
// camera is cut at the near plane first; projecting its far end through the camera would fold it
// back across the screen.
#pragma once

#include <optional>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace sg::viewer {

struct ScreenSegment {
    glm::vec2 a{0.0f}, b{0.0f};  // pixels, x right, y down from the top left
};

// The part of a..b in front of the near plane of `viewProjection` (projection * view), in pixels
// of a `viewSize` view; nullopt when all of it is behind.
std::optional<ScreenSegment> projectSegment(const glm::mat4& viewProjection, const glm::vec3& a,
                                            const glm::vec3& b, const glm::vec2& viewSize);

struct Line3 {
    glm::vec3 a{0.0f}, b{0.0f};
    bool major = false;  // every tenth line, and the two through the origin
};
// The lines of a square grid on the y = 0 plane, `halfExtent` from the origin each way, every
// `spacing` units (both > 0; at most 1000 lines each way).
std::vector<Line3> groundGrid(float halfExtent, float spacing);
// The grid spacing that keeps about ten to a hundred lines across `extent` world units: a power
// of ten.
float gridSpacingFor(float extent);

// A closed polyline around `axis` (any non-zero length) through the points `radius` from
// `center`, `segments` + 1 points with the last equal to the first.
std::vector<glm::vec3> circle(const glm::vec3& center, const glm::vec3& axis, float radius,
                              int segments);

}  // namespace sg::viewer
