// apps/viewer/render_size.hpp: the size the renderer draws the view at.
//
// The view's rectangle (panel_layout.hpp) follows the window, and a window may be made larger
// than anything the renderer can draw (xdotool windowsize 16000 16000, a window stretched over
// several monitors): past the image caps of sg/io/image.hpp (16384 per side, 8192x8192 pixels in
// all) or the driver's limit per side. Such a view is drawn at the largest size that can be, with
// its aspect ratio, and shown scaled to its rectangle, rather than Renderer::resize() refusing it
// and ending the viewer.
#pragma once

#include <string>

#include <glm/vec2.hpp>

namespace sg::viewer {

// `wanted` (each side at least 1) as it is when the renderer can draw it; otherwise scaled down,
// both sides by one factor (each at least 1 pixel), to fit at most `maxSide` pixels per side (the
// driver's limit: the smaller of GL_MAX_RENDERBUFFER_SIZE and GL_MAX_VIEWPORT_DIMS; under 1 or
// over kMaxImageDimension, that cap) and kMaxImagePixels in all.
glm::ivec2 drawableSize(glm::ivec2 wanted, int maxSide);

// What the status bar says when the view is drawn smaller than its rectangle: "The view is
// 15400x15756 pixels, more than can be drawn: drawn at 8098x8286 and shown scaled".
std::string scaledViewNote(glm::ivec2 wanted, glm::ivec2 drawn);

}  // namespace sg::viewer
