// The stats panel: frame rate and times, and what the scene and the last frame held.
#include <imgui.h>

#include "panels.hpp"

namespace sg::viewer {

void drawStatsPanel(PanelContext& context) {
    placeNextPanel(PanelSlot::Stats, context);
    if (!ImGui::Begin("Stats")) {
        ImGui::End();
        return;
    }
    // Wrapped, as the long lines would be cut off in a narrow column (a small window).
    ImGui::PushTextWrapPos(0.0f);
    if (context.scripted) {
        // Measured times differ from run to run; a scripted screenshot must not.
        ImGui::TextDisabled("fixed step: timings not shown");
        ImGui::TextDisabled("(sgview --stats prints them)");
    } else {
        const double frameMs = context.timings.frameMs.smoothed();
        ImGui::Text("%.1f fps  (%.2f ms / frame)", frameMs > 0.0 ? 1000.0 / frameMs : 0.0, frameMs);
        ImGui::Text("update + UI: %.3f ms (CPU)", context.timings.cpuMs.smoothed());
    }
    ViewerSession& session = context.session;
    if (session.hasScene()) {
        Scene& scene = session.scene();
        ImGui::Text("nodes: %zu", scene.transforms().size());
        ImGui::Text("behaviours: %zu", scene.behaviourCount());
    }
    ImGui::Text("draw calls: %d", context.renderStats.drawCalls);
    ImGui::Text("triangles: %lld", context.renderStats.triangles);
    ImGui::TextDisabled("%s", context.glRenderer.c_str());
    ImGui::PopTextWrapPos();
    ImGui::End();
}

}  // namespace sg::viewer
