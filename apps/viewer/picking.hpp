// apps/viewer/picking.hpp: which object is under the cursor.
//
// A click casts a ray from the camera through the pixel; every mesh is tested by its bounding box
// in its own frame (the shape's box, or a glTF mesh's), which under the node's world matrix is an
// oriented box, so rotated and scaled objects pick as tightly as their box. The nearest hit wins.
// Boxes are cheap and never miss a visible pixel of the shape; they may claim a little empty
// space around round shapes, which a viewer can afford.
#pragma once

#include <optional>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "sg/scene/scene.hpp"

namespace sg::viewer {

struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit
};

// The ray from the camera through `pixel` (x right, y down from the top left corner) of a view
// of `viewSize` pixels drawn with these matrices. It starts on the near plane.
Ray rayThroughPixel(const glm::mat4& view, const glm::mat4& projection, const glm::vec2& pixel,
                    const glm::vec2& viewSize);

// The ray parameter (distance along a unit direction) where it enters the axis-aligned box
// lo..hi, 0 when it starts inside, nullopt when it misses. A flat box (zero thickness) is hit.
std::optional<float> intersectBox(const Ray& ray, const glm::vec3& lo, const glm::vec3& hi);

struct PickHit {
    Transform node;
    float distance = 0.0f;  // world units from the ray's origin
};
// The nearest node whose mesh's box the ray hits; nullopt when none. Nodes with a singular world
// matrix (scaled to zero) cannot be hit.
std::optional<PickHit> pickNode(Scene& scene, const Ray& ray);

}  // namespace sg::viewer
