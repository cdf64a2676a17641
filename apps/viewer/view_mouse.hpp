// apps/viewer/view_mouse.hpp: the mouse in the 3D view (not over a panel): orbit, pan, zoom and
// click-to-select, read from Dear ImGui's view of the mouse so that panels get it first.
#pragma once

#include <glm/mat4x4.hpp>

#include "panel_layout.hpp"
#include "viewer_session.hpp"

namespace sg::viewer {

// Call after ImGuiLayer::begin(). `view` and `projection` are those of the frame on screen (the
// last one drawn), which is what the user clicked on, and `rect` is where that frame is on the
// window. Only gestures that start inside `rect` count (a drag that started there goes on
// outside it); the mouse is taken relative to its top left corner.
void handleViewMouse(ViewerSession& session, const glm::mat4& view, const glm::mat4& projection,
                     const ViewRect& rect);

}  // namespace sg::viewer
