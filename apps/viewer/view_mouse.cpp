#include "view_mouse.hpp"

#include <imgui.h>

#include "picking.hpp"

namespace sg::viewer {

void handleViewMouse(ViewerSession& session, const glm::mat4& view, const glm::mat4& projection,
                     const glm::vec2& viewSize) {
    const ImGuiIO& io = ImGui::GetIO();
    // A drag that started in the view keeps the mouse even over a panel, and one that started
    // on a panel never reaches here: ImGui decides that in WantCaptureMouse.
    if (io.WantCaptureMouse || !session.hasScene())
        return;
    const glm::vec2 delta(io.MouseDelta.x, io.MouseDelta.y);
    if (io.MouseWheel != 0.0f) {
        session.useOrbitCamera();
        session.orbit().zoom(io.MouseWheel);
    }
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
        session.useOrbitCamera();
        session.orbit().orbit(delta, viewSize.y);
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right) ||
               ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
        session.useOrbitCamera();
        session.orbit().pan(delta, viewSize.y);
    }
    // A click is a release that never went past the drag threshold.
    const float threshold = io.MouseDragThreshold;
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
        io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < threshold * threshold) {
        const Ray ray =
            rayThroughPixel(view, projection, glm::vec2(io.MousePos.x, io.MousePos.y), viewSize);
        const std::optional<PickHit> hit = pickNode(session.scene(), ray);
        session.select(hit ? hit->node : Transform());
    }
}

}  // namespace sg::viewer
