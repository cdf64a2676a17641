// Where the panels open: a column on the left (hierarchy, time, stats), the inspector on the
// right, the interpolation demo and the status bar along the bottom, leaving the middle to the
// scene. Widths are in proportion to the display up to a comfortable size, so small windows
// (and the test's screenshots) still show every panel. When the window's size changes the
// panels go back to these places for the new size (a panel the user moved or resized included):
// kept where they were, they would hang off a smaller window or float in a larger one.
#include <algorithm>
#include <array>

#include <imgui.h>

#include "panels.hpp"

namespace sg::viewer {

namespace {

// The display size each panel was last laid out for (ImGui keeps the rest of a panel's state).
std::array<ImVec2, std::size_t(PanelSlot::Status) + 1> laidOutFor{};  // Status: the last slot

}  // namespace

void placeNextPanel(PanelSlot slot, const PanelContext& context) {
    const float s = context.uiScale;
    const float width = context.displaySize.x, height = context.displaySize.y;
    const float menu = ImGui::GetFrameHeight();
    const float status = ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().WindowPadding.y;
    const float left = std::min(260.0f * s, 0.24f * width);
    const float right = std::min(340.0f * s, 0.3f * width);
    const float column = height - menu - status;
    const float hierarchy = 0.45f * column;
    const float time = std::min(170.0f * s, 0.3f * column);
    const float demo = std::min(190.0f * s, 0.35f * column);

    ImVec2 pos, size;
    switch (slot) {
        case PanelSlot::Hierarchy:
            pos = {0.0f, menu};
            size = {left, hierarchy};
            break;
        case PanelSlot::Time:
            pos = {0.0f, menu + hierarchy};
            size = {left, time};
            break;
        case PanelSlot::Stats:
            pos = {0.0f, menu + hierarchy + time};
            size = {left, column - hierarchy - time};
            break;
        case PanelSlot::Inspector:
            pos = {width - right, menu};
            size = {right, column};
            break;
        case PanelSlot::Interpolation:
            pos = {left, height - status - demo};
            size = {width - left - right, demo};
            break;
        case PanelSlot::Status:
            // Always: the status bar follows the window's size.
            ImGui::SetNextWindowPos({0.0f, height - status}, ImGuiCond_Always);
            ImGui::SetNextWindowSize({width, status}, ImGuiCond_Always);
            return;
    }
    ImVec2& last = laidOutFor[std::size_t(slot)];
    const bool resized = last.x != width || last.y != height;
    last = {width, height};
    ImGui::SetNextWindowPos(pos, resized ? ImGuiCond_Always : ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(size, resized ? ImGuiCond_Always : ImGuiCond_FirstUseEver);
}

}  // namespace sg::viewer
