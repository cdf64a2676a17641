// apps/viewer/panel_layout.hpp: where the panels open and what they leave to the 3D view.
//
// The panels have default places (panel_layout.cpp): a column on the left (hierarchy, time,
// stats), the inspector on the right, the menu bar on top, the interpolation demo and the status
// bar along the bottom. The 3D view is the free rectangle in the middle of those places, so that
// no panel covers what the camera frames: the renderer draws at that rectangle's size (and so with
// its aspect ratio) and the frame is blitted there; the mouse, the overlays and the orbit camera's
// framing all work in it. The rectangle follows the default places only: a panel the user drags
// elsewhere leaves it as it is. Without the UI (--no-ui) the view is the whole window.
//
// Everything here but panelMetrics() and placeNextPanel() (panels.hpp) is plain arithmetic, so
// tests/viewer checks it without a window.
#pragma once

#include <cstdint>
#include <optional>

#include <glm/vec2.hpp>

namespace sg::viewer {

// The sizes the layout takes from Dear ImGui's style, in UI coordinates.
struct PanelMetrics {
    float uiScale = 1.0f;       // the monitor's content scale (ImGuiLayer::uiScale())
    float menuHeight = 0.0f;    // the main menu bar: ImGui::GetFrameHeight()
    float statusHeight = 0.0f;  // the status bar: a frame and the window's padding above and below
};
// From the ImGui context's style and font; valid as soon as the font is added (before the first
// frame too).
PanelMetrics panelMetrics(float uiScale);

struct UiRect {
    glm::vec2 pos{0.0f};   // top left, UI coordinates (x right, y down)
    glm::vec2 size{0.0f};  // may be negative in a window too small for the panels
};

// The default place of every panel for a display of `display` UI units.
struct PanelLayout {
    UiRect hierarchy, time, stats, inspector, interpolation, status;
};
PanelLayout defaultPanelLayout(glm::vec2 display, const PanelMetrics& metrics);

// What the view leaves room for.
enum class ViewSurround : std::uint8_t {
    None,           // no UI (--no-ui): the view is the whole window
    Bars,           // the menu and status bars only (View > Panels off)
    Panels,         // the bars, the left column and the inspector
    PanelsAndDemo,  // and the interpolation demo above the status bar (simple_transform)
};

class ViewerSession;
// What the view leaves room for with the session's UI switches (--no-ui, View > Panels) and its
// scene (the demo's panel shows for simple_transform only). Panels shown or hidden one by one in
// the View menu do not change it.
ViewSurround viewSurround(ViewerSession& session);

// The view's rectangle, in UI coordinates and in framebuffer pixels (which differ on high-DPI
// screens), both with y down from the top left. The pixel rectangle is whole pixels inside the
// framebuffer and at least 1 x 1 however small the window; the UI rectangle is that same
// rectangle in UI units, so the two have one aspect ratio.
struct ViewRect {
    glm::vec2 pos{0.0f}, size{1.0f};       // UI coordinates
    glm::ivec2 pixelPos{0}, pixelSize{1};  // framebuffer pixels
    glm::vec2 max() const { return pos + size; }
    float aspect() const { return float(pixelSize.x) / float(pixelSize.y); }
    // The bottom edge in GL's window coordinates (origin at the bottom left).
    int glBottom(int framebufferHeight) const {
        return framebufferHeight - pixelPos.y - pixelSize.y;
    }
};
// `display` in UI coordinates and `framebuffer` in pixels are the window's (each at least 1).
ViewRect viewRect(glm::vec2 display, glm::ivec2 framebuffer, const PanelMetrics& metrics,
                  ViewSurround surround);

// The mouse at `mouse` (UI coordinates of the window) in the view's own coordinates (from its
// top left, in UI units, as rayThroughPixel() takes them with view.size), or nothing when the
// mouse is outside the view: at or past its right and bottom edges, or off the window.
std::optional<glm::vec2> mouseInView(const ViewRect& view, glm::vec2 mouse);

}  // namespace sg::viewer
