#include "overlay_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace sg::viewer {

namespace {

glm::vec2 toPixels(const glm::vec4& clip, const glm::vec2& viewSize) {
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x + 1.0f) * 0.5f * viewSize.x, (1.0f - ndc.y) * 0.5f * viewSize.y};
}

}  // namespace

std::optional<ScreenSegment> projectSegment(const glm::mat4& viewProjection, const glm::vec3& a,
                                            const glm::vec3& b, const glm::vec2& viewSize) {
    glm::vec4 ca = viewProjection * glm::vec4(a, 1.0f);
    glm::vec4 cb = viewProjection * glm::vec4(b, 1.0f);
    // In front of OpenGL's near plane: z >= -w. A little more, so that w stays well above 0.
    const auto inFront = [](const glm::vec4& c) { return c.z + c.w; };
    const float da = inFront(ca), db = inFront(cb);
    if (da < 0.0f && db < 0.0f)
        return std::nullopt;
    if (da < 0.0f)
        ca = glm::mix(ca, cb, da / (da - db));
    else if (db < 0.0f)
        cb = glm::mix(cb, ca, db / (db - da));
    if (!(ca.w > 0.0f) || !(cb.w > 0.0f))
        return std::nullopt;
    return ScreenSegment{toPixels(ca, viewSize), toPixels(cb, viewSize)};
}

std::vector<Line3> groundGrid(float halfExtent, float spacing) {
    std::vector<Line3> lines;
    if (!(halfExtent > 0.0f) || !(spacing > 0.0f))
        return lines;
    const int count = std::min(int(std::floor(halfExtent / spacing)), 1000);
    const float edge = float(count) * spacing;
    for (int i = -count; i <= count; ++i) {
        const float at = float(i) * spacing;
        const bool major = i % 10 == 0;
        lines.push_back({{at, 0.0f, -edge}, {at, 0.0f, edge}, major});
        lines.push_back({{-edge, 0.0f, at}, {edge, 0.0f, at}, major});
    }
    return lines;
}

float gridSpacingFor(float extent) {
    if (!(extent > 0.0f) || !std::isfinite(extent))
        return 1.0f;
    return std::pow(10.0f, std::floor(std::log10(extent)) - 1.0f);
}

std::vector<glm::vec3> circle(const glm::vec3& center, const glm::vec3& axis, float radius,
                              int segments) {
    const glm::vec3 n = glm::normalize(axis);
    // Any vector not parallel to n gives the circle's plane.
    const glm::vec3 helper =
        std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::vec3 u = glm::normalize(glm::cross(n, helper));
    const glm::vec3 v = glm::cross(n, u);
    std::vector<glm::vec3> points;
    points.reserve(std::size_t(segments) + 1);
    for (int i = 0; i <= segments; ++i) {
        const float angle =
            2.0f * std::numbers::pi_v<float> * float(i % segments) / float(segments);
        points.push_back(center + radius * (std::cos(angle) * u + std::sin(angle) * v));
    }
    return points;
}

}  // namespace sg::viewer
