// apps/viewer/glfw_window.hpp: the viewer's window and its OpenGL 3.3 core context (GLFW).
//
// One window per process: the constructor initializes GLFW and the destructor terminates it.
// The context is made current on the constructing thread; everything that uses GL (renderer,
// UI) must be destroyed before the window. Key and drop events are handed to the callbacks set
// here; GLFW's own callbacks for mouse, scroll and characters are left to the UI layer, which
// chains to these (Dear ImGui's GLFW back end calls callbacks installed before it).
//
// High-DPI: the framebuffer may be larger than the window (macOS, Wayland: window sizes are in
// screen coordinates) and the monitor may ask for larger UI (X11, Windows: content scale). The
// renderer draws at framebufferSize(); the UI lays out in window coordinates and scales its
// fonts by uiScale().
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

struct GLFWwindow;

namespace sg::viewer {

struct WindowSettings {
    std::string title = "sgview";
    int width = 1280;  // of the drawable area, screen coordinates
    int height = 720;
    bool visible = true;
    bool vsync = true;
};

class GlfwWindow {
  public:
    // Throws sg::Error(Unsupported) when there is no display or no OpenGL 3.3 core context,
    // with GLFW's own description.
    explicit GlfwWindow(const WindowSettings& settings);
    ~GlfwWindow();
    GlfwWindow(const GlfwWindow&) = delete;
    GlfwWindow& operator=(const GlfwWindow&) = delete;

    GLFWwindow* handle() const { return window_; }
    glm::ivec2 framebufferSize() const;
    glm::ivec2 windowSize() const;
    // How much larger than 1:1 the UI should be drawn: the monitor's content scale over what
    // the framebuffer already scales by.
    float uiScale() const;
    bool shouldClose() const;
    void requestClose();
    void setTitle(const std::string& title);
    void swapBuffers();
    static void pollEvents();
    // Sleeps until an event arrives or `seconds` pass (a minimized window has nothing to draw).
    static void waitEvents(double seconds);
    // GLFW's get-proc-address, in the form the renderer takes.
    static void* getProcAddress(const char* name);

    // GLFW key codes and actions (GLFW_PRESS, GLFW_RELEASE, GLFW_REPEAT).
    std::function<void(int key, int action)> onKey;
    std::function<void(const std::vector<std::string>& paths)> onDrop;

  private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace sg::viewer
