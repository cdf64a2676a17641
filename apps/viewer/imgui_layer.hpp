// apps/viewer/imgui_layer.hpp: Dear ImGui on the viewer's window (the GLFW and OpenGL 3 back
// ends of the Debian package's libimgui).
//
// A frame of UI is begin() (input from GLFW, then ImGui::NewFrame), the panels' ImGui calls,
// finish() (ImGui::Render: the CPU builds the draw lists) and draw() (the GPU draws them). The
// split lets the viewer time the UI's CPU cost apart from its drawing.
//
// Scripted runs must give the same picture on every run, so begin() can take a fixed frame time
// (ImGui animates nothing then by wall-clock) and ignore the real mouse (the pointer of an Xvfb
// display sits wherever the server put it, and would hover whatever panel lies there).
// No imgui.ini is read or written, for the same reason: the layout is the code's.
//
// Keys reach ImGui through a KeyRelay (key_relay.hpp), so that a key tapped between two frames
// is not lost to it; the window's own key callback (GlfwWindow::onKey) still gets every event
// at once. One ImGuiLayer at a time: ImGui has one context, and GLFW's callbacks find the layer
// through a static.
#pragma once

#include <optional>

#include "key_relay.hpp"

struct GLFWwindow;

namespace sg::viewer {

class ImGuiLayer {
  public:
    // Needs the window's context current. `uiScale` scales fonts and sizes (high-DPI).
    ImGuiLayer(GLFWwindow* window, float uiScale);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void begin(std::optional<double> fixedDeltaTime, bool ignoreMouse);
    void finish();
    void draw();

    float uiScale() const { return uiScale_; }

  private:
    using KeyCallback = void (*)(GLFWwindow*, int key, int scancode, int action, int mods);
    static void relayKey(GLFWwindow* window, int key, int scancode, int action, int mods);

    GLFWwindow* window_;
    float uiScale_;
    KeyCallback windowKeyCallback_ = nullptr;  // the one the window had installed
    KeyRelay keys_;
};

}  // namespace sg::viewer
