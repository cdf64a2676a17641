// The help overlay (H or F1): every key and mouse gesture, from the tables in key_bindings.cpp,
// so the help cannot disagree with what the keys do.
#include <algorithm>
#include <string>

#include <imgui.h>
#include <glm/common.hpp>

#include "panels.hpp"

namespace sg::viewer {

namespace {

// The help window's size when it was last drawn; none before it has been measured (an
// auto-resized window is hidden in the frame it appears in, while ImGui measures it).
ImVec2 lastHelpSize{0.0f, 0.0f};

void row(std::string_view keys, std::string_view description) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(keys.data(), keys.data() + keys.size());
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(description.data(), description.data() + description.size());
}

void table(const char* id, const char* title, auto&& rows) {
    ImGui::Spacing();
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.4f, 1.0f), "%s", title);
    ImGui::Separator();
    if (ImGui::BeginTable(id, 2, ImGuiTableFlags_SizingFixedFit)) {
        rows();
        ImGui::EndTable();
    }
}

}  // namespace

void drawHelpOverlay(PanelContext& context) {
    // Centred on the view (the scene the keys act on), not on the window, and kept between the
    // menu and status bars: a help taller than that band (a small window) scrolls instead of
    // covering the menu bar with its title. Placed before Begin(): moved inside it, the window
    // had its title bar and clipping drawn where it was first put (over the menus, the last row
    // cut off). Its size is known only inside, so the place is worked out from the size it had
    // last frame, the same but when the window was resized; before it is known, the centre is
    // the pivot dividing the window as it divides the band, which keeps a window of any size up
    // to the band's inside it.
    const PanelMetrics metrics = panelMetrics(context.uiScale);
    const glm::vec2 low(0.0f, metrics.menuHeight);
    const glm::vec2 high(context.displaySize.x,
                         std::max(low.y + 1.0f, context.displaySize.y - metrics.statusHeight));
    const glm::vec2 centre = glm::clamp(context.view.pos + 0.5f * context.view.size, low, high);
    if (lastHelpSize.x > 0.0f) {
        const glm::vec2 size(lastHelpSize.x, lastHelpSize.y);
        const glm::vec2 corner = glm::clamp(centre - 0.5f * size, low, glm::max(low, high - size));
        ImGui::SetNextWindowPos({corner.x, corner.y}, ImGuiCond_Always);
    } else {
        const glm::vec2 pivot = (centre - low) / glm::max(high - low, glm::vec2(1.0f));
        ImGui::SetNextWindowPos({centre.x, centre.y}, ImGuiCond_Always, {pivot.x, pivot.y});
    }
    ImGui::SetNextWindowSizeConstraints({0.0f, 0.0f}, {high.x - low.x, high.y - low.y});
    ImGui::SetNextWindowBgAlpha(0.92f);
    bool open = true;
    if (!ImGui::Begin("Help (H or F1 closes)", &open,
                      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                          ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::End();
        return;
    }
    if (!ImGui::IsWindowAppearing())
        lastHelpSize = ImGui::GetWindowSize();
    table("viewer", "Viewer keys", [] {
        const auto bindings = viewerKeyBindings();
        for (std::size_t i = 0; i < bindings.size(); ++i) {
            // Keys that share a command (H and F1) share a row.
            std::string keys(bindings[i].keyLabel);
            while (i + 1 < bindings.size() && bindings[i + 1].command == bindings[i].command)
                keys += " / " + std::string(bindings[++i].keyLabel);
            row(keys, bindings[i].description);
        }
    });
    table("scene", "Scene keys (to the behaviours; not while typing in a field)", [] {
        for (const HelpRow& help : sceneKeyHelp())
            row(help.keys, help.description);
    });
    table("mouse", "Mouse (in the view, not over a panel)", [] {
        for (const HelpRow& help : mouseHelp())
            row(help.keys, help.description);
    });
    ImGui::End();
    if (!open)
        context.session.flags().help = false;
}

}  // namespace sg::viewer
