#include "glfw_window.hpp"

#include <string>
#include <string_view>

// AddressSanitizer is on: GCC defines __SANITIZE_ADDRESS__, clang answers __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define SG_VIEWER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SG_VIEWER_ASAN 1
#endif
#endif

#ifdef SG_VIEWER_ASAN
#include <dlfcn.h>
#include <link.h>
#endif

#define GLFW_INCLUDE_NONE  // GL comes through sg::gl::Functions, never through headers
#include <GLFW/glfw3.h>

#include "sg/core/error.hpp"

namespace sg::viewer {

namespace {

// GLFW reports errors through a callback; the last one says why a call failed.
std::string& lastGlfwError() {
    static std::string text;
    return text;
}

void recordError(int code, const char* description) {
    lastGlfwError() = std::string(description != nullptr ? description : "unknown error") +
                      " (GLFW error " + std::to_string(code) + ")";
}

[[noreturn]] void failWith(const std::string& what) {
    const std::string& reason = lastGlfwError();
    throw Error(ErrorCode::Unsupported,
                "GlfwWindow::GlfwWindow(): " + what + (reason.empty() ? "" : ": " + reason));
}

#ifdef SG_VIEWER_ASAN
// Under AddressSanitizer: pins the OpenGL driver Mesa loaded for this context (swrast_dri.so
// under Xvfb) so that it stays loaded to the end of the process. Mesa unloads it when GLFW closes
// the X display, before LeakSanitizer looks, and the driver's process-lifetime allocations then
// show up as leaks from "<unknown module>", which no suppression can name. Loaded, they are
// reachable from its globals and nothing is reported; lsan_suppressions.cpp covers what a
// driver really leaks. Only the driver file's name is matched, no path is assumed.
void pinGlDriver() {
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            const std::string_view name = info->dlpi_name != nullptr ? info->dlpi_name : "";
            if (name.ends_with("_dri.so"))
                dlopen(info->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
            return 0;
        },
        nullptr);
}
#endif

GlfwWindow* owner(GLFWwindow* window) {
    return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(window));
}

void keyCallback(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
    if (GlfwWindow* self = owner(window); self != nullptr && self->onKey)
        self->onKey(key, action);
}

void dropCallback(GLFWwindow* window, int count, const char** paths) {
    GlfwWindow* self = owner(window);
    if (self == nullptr || !self->onDrop)
        return;
    self->onDrop(std::vector<std::string>(paths, paths + count));
}

}  // namespace

GlfwWindow::GlfwWindow(const WindowSettings& settings) {
    glfwSetErrorCallback(recordError);
    if (glfwInit() != GLFW_TRUE)
        failWith("cannot initialize GLFW (is there a display? $DISPLAY or $WAYLAND_DISPLAY)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, settings.visible ? GLFW_TRUE : GLFW_FALSE);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_FALSE);  // sizes as asked; the UI scales itself
    // The renderer multisamples offscreen and blits; the window needs no samples or depth.
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
    window_ =
        glfwCreateWindow(settings.width, settings.height, settings.title.c_str(), nullptr, nullptr);
    if (window_ == nullptr) {
        glfwTerminate();
        failWith("cannot open an OpenGL 3.3 core window");
    }
    glfwSetWindowUserPointer(window_, this);
    glfwMakeContextCurrent(window_);
#ifdef SG_VIEWER_ASAN
    pinGlDriver();
#endif
    glfwSwapInterval(settings.vsync ? 1 : 0);
    glfwSetKeyCallback(window_, keyCallback);
    glfwSetDropCallback(window_, dropCallback);
}

GlfwWindow::~GlfwWindow() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

glm::ivec2 GlfwWindow::framebufferSize() const {
    glm::ivec2 size(0);
    glfwGetFramebufferSize(window_, &size.x, &size.y);
    return size;
}

glm::ivec2 GlfwWindow::windowSize() const {
    glm::ivec2 size(0);
    glfwGetWindowSize(window_, &size.x, &size.y);
    return size;
}

float GlfwWindow::uiScale() const {
    float x = 1.0f, y = 1.0f;
    glfwGetWindowContentScale(window_, &x, &y);
    const glm::ivec2 window = windowSize(), framebuffer = framebufferSize();
    const float framebufferScale = window.x > 0 ? float(framebuffer.x) / float(window.x) : 1.0f;
    const float scale = framebufferScale > 0.0f ? x / framebufferScale : 1.0f;
    return scale > 0.0f ? scale : 1.0f;
}

bool GlfwWindow::shouldClose() const {
    return glfwWindowShouldClose(window_) != 0;
}

void GlfwWindow::requestClose() {
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void GlfwWindow::setTitle(const std::string& title) {
    glfwSetWindowTitle(window_, title.c_str());
}

void GlfwWindow::swapBuffers() {
    glfwSwapBuffers(window_);
}

void GlfwWindow::pollEvents() {
    glfwPollEvents();
}

void GlfwWindow::waitEvents(double seconds) {
    glfwWaitEventsTimeout(seconds);
}

void* GlfwWindow::getProcAddress(const char* name) {
    // POSIX lets function pointers round-trip through void*; every GL loader relies on it.
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

}  // namespace sg::viewer
