// apps/viewer/view_target.hpp: puts the renderer's frame into the view's rectangle of the window
// (between the panels, panel_layout.hpp), the rest of the window a neutral grey.
#pragma once

#include <glm/vec2.hpp>

#include "panel_layout.hpp"
#include "sg/render/gl_functions.hpp"
#include "sg/render/renderer.hpp"

namespace sg::viewer {

// The window's default framebuffer (`framebuffer` pixels) all grey: no frame to show.
void clearWindow(const gl::Functions& gl, glm::ivec2 framebuffer);

// The renderer's last frame, as stored (sRGB-encoded bytes), copied into `view`, the window
// around it grey. A view that fills the window (--no-ui) is blitted alone, so its pictures stay
// byte for byte those of `sg render`. Leaves framebuffer 0 bound.
void presentView(const gl::Functions& gl, render::Renderer& renderer, const ViewRect& view,
                 glm::ivec2 framebuffer);

}  // namespace sg::viewer
