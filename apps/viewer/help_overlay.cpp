// The help overlay (H or F1): every key and mouse gesture, from the tables in key_bindings.cpp,
// so the help cannot disagree with what the keys do.
#include <algorithm>
#include <string>

#include <imgui.h>

#include "panels.hpp"

namespace sg::viewer {

namespace {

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
    // covering the menu bar with its title.
    const PanelMetrics metrics = panelMetrics(context.uiScale);
    const float top = metrics.menuHeight;
    const float band = std::max(1.0f, context.displaySize.y - metrics.statusHeight - top);
    const glm::vec2 centre = context.view.pos + 0.5f * context.view.size;
    ImGui::SetNextWindowPos({centre.x, centre.y}, ImGuiCond_Always, {0.5f, 0.5f});
    ImGui::SetNextWindowSizeConstraints({0.0f, 0.0f}, {context.displaySize.x, band});
    ImGui::SetNextWindowBgAlpha(0.92f);
    bool open = true;
    if (!ImGui::Begin("Help (H or F1 closes)", &open,
                      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                          ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::End();
        return;
    }
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    const ImVec2 kept{
        std::clamp(pos.x, 0.0f, std::max(0.0f, context.displaySize.x - size.x)),
        std::clamp(pos.y, top,
                   std::max(top, context.displaySize.y - metrics.statusHeight - size.y))};
    if (kept.x != pos.x || kept.y != pos.y)
        ImGui::SetWindowPos(kept);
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
