// Lines drawn over the rendered frame, behind the panels: the ground grid with the world axes
// (G), and the selected object's gimbal rings for the inspector's Euler order, which show gimbal
// lock as it happens (the inner ring's axis swings onto the outer one's).
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <imgui.h>
#include <glm/gtc/quaternion.hpp>
#include <glm/trigonometric.hpp>

#include "overlay_geometry.hpp"
#include "panels.hpp"
#include "picking.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/render/scene_frame.hpp"

namespace sg::viewer {

namespace {

// Projects into the view's rectangle (`origin`, `size`: UI coordinates of the window), whose
// frame the matrices drew.
struct Painter {
    ImDrawList* draw;
    glm::mat4 viewProjection;
    glm::mat4 view;  // the camera's, alone
    glm::vec2 origin;
    glm::vec2 size;

    void line(const glm::vec3& a, const glm::vec3& b, ImU32 colour, float thickness) const {
        if (const auto s = projectSegment(viewProjection, a, b, size))
            draw->AddLine(at(s->a), at(s->b), colour, thickness);
    }
    void polyline(const std::vector<glm::vec3>& points, ImU32 colour, float thickness) const {
        for (std::size_t i = 1; i < points.size(); ++i)
            line(points[i - 1], points[i], colour, thickness);
    }
    void label(const glm::vec3& point, ImU32 colour, const char* text) const {
        if (const auto s = projectSegment(viewProjection, point, point, size))
            draw->AddText({origin.x + s->a.x + 3.0f, origin.y + s->a.y - 7.0f}, colour, text);
    }
    // A label at the end of from..to, or where the line leaves the view when that end is out of
    // sight: the world axes reach far beyond the view in a large scene (simple_transform's
    // 100-unit plane), and labelled at their tips their names never showed.
    void labelEnd(const glm::vec3& from, const glm::vec3& to, ImU32 colour,
                  const char* text) const {
        const auto s = projectSegment(viewProjection, from, to, size);
        if (!s)
            return;
        // Drawn from (x + 3, y - 16), above and right of the end (on the line, the X axis's
        // red label vanished into it): the points whose label is whole inside.
        const glm::vec2 textSize(ImGui::CalcTextSize(text).x, ImGui::GetFontSize());
        const glm::vec2 lo(-1.0f, 18.0f);
        const glm::vec2 hi(size.x - 5.0f - textSize.x, size.y + 14.0f - textSize.y);
        if (const auto end = visibleEnd(s->a, s->b, lo, hi))
            draw->AddText({origin.x + end->x + 3.0f, origin.y + end->y - 16.0f}, colour, text);
    }
    // The point of a..b nearest b inside [lo, hi] (Liang-Barsky), or nullopt when none is.
    static std::optional<glm::vec2> visibleEnd(glm::vec2 a, glm::vec2 b, glm::vec2 lo,
                                               glm::vec2 hi) {
        if (hi.x < lo.x || hi.y < lo.y)
            return std::nullopt;  // a view smaller than the label
        float t0 = 0.0f, t1 = 1.0f;
        const glm::vec2 d = b - a;
        for (int i = 0; i < 2; ++i) {
            if (d[i] == 0.0f) {
                if (a[i] < lo[i] || a[i] > hi[i])
                    return std::nullopt;
                continue;
            }
            float enter = (lo[i] - a[i]) / d[i], leave = (hi[i] - a[i]) / d[i];
            if (enter > leave)
                std::swap(enter, leave);
            t0 = std::max(t0, enter);
            t1 = std::min(t1, leave);
        }
        if (!(t0 <= t1))
            return std::nullopt;
        return a + t1 * d;
    }
    ImVec2 at(const glm::vec2& p) const { return {origin.x + p.x, origin.y + p.y}; }
};

ImU32 axisColour(Axis axis, float alpha = 1.0f) {
    const ImVec4 colours[] = {
        {0.95f, 0.3f, 0.3f, alpha}, {0.4f, 0.9f, 0.35f, alpha}, {0.35f, 0.55f, 1.0f, alpha}};
    return ImGui::ColorConvertFloat4ToU32(colours[int(axis)]);
}

void gridAndAxes(const Painter& paint, Scene& scene) {
    const render::BoundingSphere bounds = render::meshBounds(scene);
    const float halfExtent = std::max(10.0f, 2.0f * bounds.radius);
    const float spacing = gridSpacingFor(2.0f * halfExtent);
    const ImU32 minor = IM_COL32(200, 200, 200, 60), major = IM_COL32(220, 220, 220, 130);
    for (const Line3& l : groundGrid(halfExtent, spacing))
        paint.line(l.a, l.b, l.major ? major : minor, 1.0f);
    const float length = 0.5f * halfExtent;
    const char* names[] = {"X", "Y", "Z"};
    for (int i = 0; i < 3; ++i) {
        glm::vec3 tip(0.0f);
        tip[i] = length;
        paint.line(glm::vec3(0.0f), tip, axisColour(Axis(i)), 2.0f);
        paint.labelEnd(glm::vec3(0.0f), tip, axisColour(Axis(i)), names[i]);
    }
}

void gimbalRingsOverlay(const Painter& paint, Scene& scene, const Transform& node,
                        const InspectorState& inspector) {
    const glm::vec3 degrees =
        inspector.euler.displayedDegrees(node.handle(), node.localRotation(), inspector.convention);
    const EulerAngles<float> euler{glm::radians(degrees), inspector.convention};
    const GimbalRings rings = gimbalRings(euler);
    const bool locked = gimbalStatus(euler).state == GimbalState::Locked;
    const Transform parent = node.parent();
    const glm::quat toWorld = parent ? parent.rotation() : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
    const glm::vec3 center = node.position();
    const float radius = 1.2f * render::meshBounds(scene, node).radius;
    // Rings around the eye (the camera looked through, selected) project to lines across the
    // whole view, which say nothing: none are drawn then.
    const glm::vec4 eyeSpace = paint.view * glm::vec4(center, 1.0f);
    if (glm::length(glm::vec3(eyeSpace)) < 1.2f * radius)
        return;
    const float radii[] = {radius, 0.85f * radius, 0.7f * radius};  // outer gimbal largest
    const ImU32 lockColour = IM_COL32(255, 150, 30, 255);
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 axis = sg::rotate(toWorld, rings.axes[std::size_t(i)]);
        // At the lock the outer and inner rings lie in one plane: both drawn in warning orange.
        const bool highlight = locked && i != 1;
        const ImU32 colour = highlight ? lockColour : axisColour(rings.names[std::size_t(i)]);
        paint.polyline(circle(center, axis, radii[i], 64), colour, highlight ? 3.0f : 2.0f);
        paint.line(center - axis * radii[i] * 1.15f, center + axis * radii[i] * 1.15f,
                   axisColour(rings.names[std::size_t(i)], 0.6f), 1.0f);
    }
    if (locked)
        paint.label(center + glm::vec3(0.0f, radius, 0.0f), lockColour, "GIMBAL LOCK");
}

}  // namespace

void drawSceneOverlays(PanelContext& context, const InspectorState& inspector) {
    ViewerSession& session = context.session;
    if (!session.hasScene())
        return;
    const ViewRect& view = context.view;
    const Painter paint{ImGui::GetBackgroundDrawList(),
                        context.frame.projection * context.frame.view, context.frame.view, view.pos,
                        view.size};
    // Cut at the view's edges: a ring or label that leaves the view stays off the dark margin.
    paint.draw->PushClipRect({view.pos.x, view.pos.y}, {view.max().x, view.max().y}, true);
    Scene& scene = session.scene();
    if (session.flags().grid)
        gridAndAxes(paint, scene);
    const Transform selected = session.selected();
    if (selected && session.flags().gimbalRings)
        gimbalRingsOverlay(paint, scene, selected, inspector);
    paint.draw->PopClipRect();
}

}  // namespace sg::viewer
