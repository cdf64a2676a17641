// Where the panels open: a column on the left (hierarchy, time, stats), the inspector on the
// right, the interpolation demo and the status bar along the bottom, leaving the middle to the
// scene (viewRect(), panel_layout.hpp). Widths are in proportion to the display up to a
// comfortable size, so small windows (and the test's screenshots) still show every panel. When
// the window's size changes the panels go back to these places for the new size (a panel the
// user moved or resized included): kept where they were, they would hang off a smaller window or
// float in a larger one.
#include "panel_layout.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <imgui.h>

#include "interpolation_demo.hpp"
#include "panels.hpp"

namespace sg::viewer {

namespace {

// The display size each panel was last laid out for (ImGui keeps the rest of a panel's state).
std::array<ImVec2, std::size_t(PanelSlot::Status) + 1> laidOutFor{};  // Status: the last slot

// The numbers both the panels and the view are placed by.
struct Bands {
    float left, right;  // the left column's and the inspector's widths
    float column;       // the height between the menu bar and the status bar
    float hierarchy, time, demo;
};

Bands bandsFor(glm::vec2 display, const PanelMetrics& m) {
    const float s = m.uiScale;
    Bands b{};
    b.left = std::min(260.0f * s, 0.24f * display.x);
    b.right = std::min(340.0f * s, 0.3f * display.x);
    b.column = display.y - m.menuHeight - m.statusHeight;
    b.hierarchy = 0.45f * b.column;
    b.time = std::min(170.0f * s, 0.3f * b.column);
    b.demo = std::min(190.0f * s, 0.35f * b.column);
    return b;
}

// An edge in UI units to whole framebuffer pixels, 0..limit: up for a left or top edge, down
// for a right or bottom one (`inward`), so that the view never reaches under a panel placed at
// a fraction of a pixel. (A thousandth of a pixel is float's noise, not a panel.)
int toPixels(float ui, float scale, int limit, float inward) {
    const float pixels =
        inward > 0.0f ? std::ceil(ui * scale - 1e-3f) : std::floor(ui * scale + 1e-3f);
    if (!(pixels > 0.0f))  // NaN too
        return 0;
    return pixels >= float(limit) ? limit : int(pixels);
}

}  // namespace

PanelMetrics panelMetrics(float uiScale) {
    const ImGuiStyle& style = ImGui::GetStyle();
    float font = ImGui::GetFontSize();  // inside a frame
    if (font <= 0.0f) {                 // before the first one: the font as it was added
        const ImFontAtlas& fonts = *ImGui::GetIO().Fonts;
        font = fonts.ConfigData.empty() ? 13.0f * uiScale : fonts.ConfigData[0].SizePixels;
    }
    const float frame = font + 2.0f * style.FramePadding.y;  // ImGui::GetFrameHeight()
    return {uiScale, frame, frame + 2.0f * style.WindowPadding.y};
}

PanelLayout defaultPanelLayout(glm::vec2 display, const PanelMetrics& m) {
    const Bands b = bandsFor(display, m);
    const float menu = m.menuHeight;
    PanelLayout layout;
    layout.hierarchy = {{0.0f, menu}, {b.left, b.hierarchy}};
    layout.time = {{0.0f, menu + b.hierarchy}, {b.left, b.time}};
    layout.stats = {{0.0f, menu + b.hierarchy + b.time}, {b.left, b.column - b.hierarchy - b.time}};
    layout.inspector = {{display.x - b.right, menu}, {b.right, b.column}};
    layout.interpolation = {{b.left, display.y - m.statusHeight - b.demo},
                            {display.x - b.left - b.right, b.demo}};
    layout.status = {{0.0f, display.y - m.statusHeight}, {display.x, m.statusHeight}};
    return layout;
}

ViewRect viewRect(glm::vec2 display, glm::ivec2 framebuffer, const PanelMetrics& m,
                  ViewSurround surround) {
    display = glm::max(display, glm::vec2(1.0f));
    framebuffer = glm::max(framebuffer, glm::ivec2(1));
    const Bands b = bandsFor(display, m);
    glm::vec2 lo(0.0f), hi = display;  // UI units
    if (surround != ViewSurround::None) {
        lo.y = m.menuHeight;
        hi.y = display.y - m.statusHeight;
    }
    if (surround == ViewSurround::Panels || surround == ViewSurround::PanelsAndDemo) {
        lo.x = b.left;
        hi.x = display.x - b.right;
    }
    if (surround == ViewSurround::PanelsAndDemo)
        hi.y -= std::max(b.demo, 0.0f);

    // Whole pixels, at least one each way, inside the framebuffer.
    const glm::vec2 scale = glm::vec2(framebuffer) / display;
    ViewRect view;
    for (int i = 0; i < 2; ++i) {
        const int first =
            std::min(toPixels(lo[i], scale[i], framebuffer[i], 1.0f), framebuffer[i] - 1);
        const int last = std::max(toPixels(hi[i], scale[i], framebuffer[i], -1.0f), first + 1);
        view.pixelPos[i] = first;
        view.pixelSize[i] = last - first;
        view.pos[i] = float(first) / scale[i];
        view.size[i] = float(last - first) / scale[i];
    }
    return view;
}

std::optional<glm::vec2> mouseInView(const ViewRect& view, glm::vec2 mouse) {
    const glm::vec2 local = mouse - view.pos;
    // Written so that NaN and ImGui's "no mouse" (-FLT_MAX) are outside.
    if (!(local.x >= 0.0f && local.y >= 0.0f && local.x < view.size.x && local.y < view.size.y))
        return std::nullopt;
    return local;
}

ViewSurround viewSurround(ViewerSession& session) {
    const ViewFlags& flags = session.flags();
    if (!flags.ui)
        return ViewSurround::None;
    if (!flags.panels)
        return ViewSurround::Bars;
    // The demo's panel shows for a scene with its two cubes (interpolation_panel.cpp).
    const bool demo = session.hasScene() && session.scene().find(kEulerCubePath) &&
                      session.scene().find(kSlerpCubePath);
    return demo ? ViewSurround::PanelsAndDemo : ViewSurround::Panels;
}

void placeNextPanel(PanelSlot slot, const PanelContext& context) {
    const glm::vec2 display = context.displaySize;
    const PanelLayout layout = defaultPanelLayout(display, panelMetrics(context.uiScale));
    UiRect place;
    switch (slot) {
        case PanelSlot::Hierarchy:
            place = layout.hierarchy;
            break;
        case PanelSlot::Time:
            place = layout.time;
            break;
        case PanelSlot::Stats:
            place = layout.stats;
            break;
        case PanelSlot::Inspector:
            place = layout.inspector;
            break;
        case PanelSlot::Interpolation:
            place = layout.interpolation;
            break;
        case PanelSlot::Status:
            // Always: the status bar follows the window's size.
            ImGui::SetNextWindowPos({layout.status.pos.x, layout.status.pos.y}, ImGuiCond_Always);
            ImGui::SetNextWindowSize({layout.status.size.x, layout.status.size.y},
                                     ImGuiCond_Always);
            return;
    }
    ImVec2& last = laidOutFor[std::size_t(slot)];
    const bool resized = last.x != display.x || last.y != display.y;
    last = {display.x, display.y};
    const ImGuiCond cond = resized ? ImGuiCond_Always : ImGuiCond_FirstUseEver;
    ImGui::SetNextWindowPos({place.pos.x, place.pos.y}, cond);
    ImGui::SetNextWindowSize({place.size.x, place.size.y}, cond);
}

}  // namespace sg::viewer
