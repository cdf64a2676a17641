#include "view_target.hpp"

namespace sg::viewer {

namespace {

// Behind the panels, where no view is: the viewer's neutral dark grey (as when nothing can be
// drawn).
constexpr float kMargin = 0.1f;

}  // namespace

void clearWindow(const gl::Functions& gl, glm::ivec2 framebuffer) {
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.Viewport(0, 0, framebuffer.x, framebuffer.y);
    gl.ClearColor(kMargin, kMargin, kMargin, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
}

void presentView(const gl::Functions& gl, render::Renderer& renderer, const ViewRect& view,
                 glm::ivec2 framebuffer) {
    if (view.pixelPos != glm::ivec2(0) || view.pixelSize != framebuffer)
        clearWindow(gl, framebuffer);
    renderer.blitTo(0, view.pixelPos.x, view.glBottom(framebuffer.y), view.pixelSize.x,
                    view.pixelSize.y);
}

}  // namespace sg::viewer
