// The Euler-versus-quaternion panel: one slider t drives both of simple_transform's cubes, the
// yellow one along linearly interpolated Euler angles, the magenta one along a slerp, with each
// path's angle from its start plotted over t, so the difference is seen and measured side by side.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <glm/trigonometric.hpp>

#include "interpolation_demo.hpp"
#include "panels.hpp"
#include "sg/math/quaternion.hpp"

namespace sg::viewer {

namespace {

constexpr int kSamples = 41;

// Degrees the path has turned from where it started, at t.
template <typename Path>
float turnedDegrees(Path&& path, float t) {
    return glm::degrees(sg::angleBetween(path(0.0f), path(t)));
}

// The path's quaternion at t, and how far it has turned from its start plotted over all t.
template <typename Path>
void pathColumn(const char* title, const ImVec4& colour, Path&& path, float t) {
    ImGui::PushStyleColor(ImGuiCol_Text, colour);
    ImGui::TextWrapped("%s", title);
    ImGui::PopStyleColor();
    const glm::quat q = path(t);
    // Noise such as -1e-8 shows as 0, not -0.000.
    const auto tidy = [](float v) { return std::abs(v) < 5e-4f ? 0.0f : v; };
    ImGui::TextWrapped("q (%.3f, %.3f, %.3f, %.3f)", tidy(q.x), tidy(q.y), tidy(q.z), tidy(q.w));
    std::array<float, kSamples> curve{};
    for (int i = 0; i < kSamples; ++i)
        curve[std::size_t(i)] = turnedDegrees(path, float(i) / float(kSamples - 1));
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%.1f deg from the start", turnedDegrees(path, t));
    ImGui::PlotLines("##curve", curve.data(), kSamples, 0, overlay, 0.0f, 180.0f,
                     ImVec2(ImGui::GetContentRegionAvail().x, ImGui::GetFontSize() * 3.0f));
}

}  // namespace

void drawInterpolationPanel(PanelContext& context, InterpolationState& state) {
    ViewerSession& session = context.session;
    if (!session.hasScene())
        return;
    Scene& scene = session.scene();
    Transform eulerCube = scene.find(kEulerCubePath);
    Transform slerpCube = scene.find(kSlerpCubePath);
    if (!eulerCube || !slerpCube)
        return;  // only simple_transform.json has the cubes
    if (state.generation != session.sceneGeneration()) {
        state = InterpolationState{};  // a new scene starts where its file does
        state.generation = session.sceneGeneration();
    }
    placeNextPanel(PanelSlot::Interpolation, context);
    if (!ImGui::Begin("Euler angles vs quaternion slerp")) {
        ImGui::End();
        return;
    }
    // Wrapped: on one line its end was cut off at the panel's edge at 1280x720 already.
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled(
        "Yellow: (0,180,0) -> (180,0,180), one orientation at both ends. "
        "Magenta: 180 about Y -> 180 about (1,0,1).");
    ImGui::PopTextWrapPos();
    bool changed = ImGui::SliderFloat("t", &state.t, 0.0f, 1.0f, "t = %.3f");
    ImGui::SameLine();
    ImGui::Checkbox("animate", &state.animate);
    if (state.animate) {
        // There and back in 4 s of real time, so it plays also while the scene is paused.
        state.t += state.direction * ImGui::GetIO().DeltaTime * 0.5f;
        if (state.t > 1.0f || state.t < 0.0f) {
            state.direction = -state.direction;
            state.t = std::clamp(state.t, 0.0f, 1.0f);
        }
        changed = true;
    }
    if (changed) {
        eulerCube.setLocalRotation(eulerPathRotation(state.t));
        slerpCube.setLocalRotation(slerpPathRotation(state.t));
    }
    const glm::vec3 e = eulerPathDegrees(state.t);
    if (ImGui::BeginTable("paths", 2, ImGuiTableFlags_SizingStretchSame)) {
        ImGui::TableNextColumn();
        pathColumn("Yellow: Euler angles, linear", ImVec4(1.0f, 0.92f, 0.2f, 1.0f),
                   eulerPathRotation, state.t);
        ImGui::TextWrapped("(x, y, z) (%.1f, %.1f, %.1f)%s", e.x, e.y, e.z,
                           std::abs(e.x - 90.0f) < 0.5f ? " gimbal lock" : "");
        ImGui::TableNextColumn();
        pathColumn("Magenta: quaternion slerp", ImVec4(1.0f, 0.3f, 1.0f, 1.0f), slerpPathRotation,
                   state.t);
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextDisabled("shortest arc, constant speed");
        ImGui::PopTextWrapPos();
        ImGui::EndTable();
    }
    ImGui::End();
}

}  // namespace sg::viewer
