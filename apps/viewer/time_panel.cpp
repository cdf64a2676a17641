// The time panel: play, pause, step, speed and a slider that scrubs the scene to any time (the
// scene is deterministic, so going back is a reload and a re-run to that time).
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "panels.hpp"
#include "ui_fields.hpp"

namespace sg::viewer {

void drawTimePanel(PanelContext& context) {
    placeNextPanel(PanelSlot::Time, context);
    if (!ImGui::Begin("Time")) {
        ImGui::End();
        return;
    }
    ViewerSession& session = context.session;
    TimeControl& time = session.time();
    if (ImGui::Button(time.paused() ? "Play" : "Pause"))
        session.run(ViewerCommand::TogglePause);
    // In a narrow column the buttons go on to a second line rather than off the panel's edge.
    sameLineIfFits(buttonWidth("Step"));
    if (ImGui::Button("Step"))
        session.run(ViewerCommand::SingleStep);
    sameLineIfFits(buttonWidth("Slower"));
    if (ImGui::Button("Slower"))
        session.run(ViewerCommand::Slower);
    sameLineIfFits(buttonWidth("Faster"));
    if (ImGui::Button("Faster"))
        session.run(ViewerCommand::Faster);
    ImGui::Text("speed %gx%s", time.speed(), time.paused() ? ", paused" : "");
    if (session.hasScene()) {
        const double now = session.scene().time();
        // The slider reaches a bit beyond now, in whole 10 s, so it has room to scrub ahead. Its
        // floats stop at 1e38 s: ImGui asserts on a range past FLT_MAX / 2 (a huge --dt).
        constexpr double kMaxRange = 1e38;
        const double range =
            std::min(std::max(10.0, std::ceil((now + 1.0) / 10.0) * 10.0), kMaxRange);
        float t = float(std::min(now, range));
        ImGui::SetNextItemWidth(-1.0f);
        if (sliderFloat("##time", &t, 0.0f, float(range), "t = %.3f s"))
            session.scrubTo(double(t));
    }
    ImGui::End();
}

}  // namespace sg::viewer
