// apps/viewer/view_mouse.hpp: the mouse in the 3D view (not over a panel): orbit, pan, zoom and
// click-to-select, read from Dear ImGui's view of the mouse so that panels get it first.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "viewer_session.hpp"

namespace sg::viewer {

// Call after ImGuiLayer::begin(). `view` and `projection` are those of the frame on screen (the
// last one drawn), which is what the user clicked on; `viewSize` is in UI coordinates.
void handleViewMouse(ViewerSession& session, const glm::mat4& view, const glm::mat4& projection,
                     const glm::vec2& viewSize);

}  // namespace sg::viewer
