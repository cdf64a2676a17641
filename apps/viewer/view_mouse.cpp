#include "view_mouse.hpp"

#include <imgui.h>

#include "picking.hpp"

namespace sg::viewer {

namespace {

glm::vec2 toVec(const ImVec2& v) {
    return {v.x, v.y};
}

bool startedInView(const ViewRect& rect, ImGuiMouseButton button) {
    return mouseInView(rect, toVec(ImGui::GetIO().MouseClickedPos[button])).has_value();
}

}  // namespace

void handleViewMouse(ViewerSession& session, const glm::mat4& view, const glm::mat4& projection,
                     const ViewRect& rect) {
    const ImGuiIO& io = ImGui::GetIO();
    // A drag that started in the view keeps the mouse even over a panel, and one that started
    // on a panel never reaches here: ImGui decides that in WantCaptureMouse. One that started
    // beside the view (on the margin a moved panel uncovers) is nobody's.
    if (io.WantCaptureMouse || !session.hasScene())
        return;
    const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
    if (io.MouseWheel != 0.0f && mouseInView(rect, toVec(io.MousePos))) {
        session.useOrbitCamera();
        session.orbit().zoom(io.MouseWheel);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        if (startedInView(rect, ImGuiMouseButton_Left)) {
            session.useOrbitCamera();
            session.orbit().orbit(delta, rect.size.y);
        }
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
               ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
        const ImGuiMouseButton button = ImGui::IsMouseDragging(ImGuiMouseButton_Right)
                                            ? ImGuiMouseButton_Right
                                            : ImGuiMouseButton_Middle;
        if (startedInView(rect, button)) {
            session.useOrbitCamera();
            session.orbit().pan(delta, rect.size.y);
        }
    }
    // A click is a release that never went past the drag threshold, inside the view.
    const float threshold = io.MouseDragThreshold;
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
        io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < threshold * threshold) {
        if (const std::optional<glm::vec2> pixel = mouseInView(rect, toVec(io.MousePos))) {
            const Ray ray = rayThroughPixel(view, projection, *pixel, rect.size);
            const std::optional<PickHit> hit = pickNode(session.scene(), ray);
            session.select(hit ? hit->node : Transform());
        }
    }
}

}  // namespace sg::viewer
