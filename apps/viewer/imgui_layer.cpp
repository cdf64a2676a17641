#include "imgui_layer.hpp"

#include <algorithm>
#include <cfloat>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "sg/core/error.hpp"

namespace sg::viewer {

namespace {
constexpr double kMinUiStep = 1e-6;    // seconds
constexpr double kMaxUiStep = 3600.0;  // seconds
}  // namespace

ImGuiLayer::ImGuiLayer(GLFWwindow* window, float uiScale) : uiScale_(uiScale) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGui::GetStyle().ScaleAllSizes(uiScale_);
    // The default font drawn at the scaled size stays sharp, unlike FontGlobalScale.
    ImFontConfig font;
    font.SizePixels = 13.0f * uiScale_;
    io.Fonts->AddFontDefault(&font);
    // install_callbacks: ImGui chains to the key and drop callbacks GlfwWindow installed first.
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true) || !ImGui_ImplOpenGL3_Init("#version 330")) {
        ImGui::DestroyContext();
        throw Error(ErrorCode::Unsupported,
                    "ImGuiLayer::ImGuiLayer(): Dear ImGui's GLFW or OpenGL 3 back end failed");
    }
}

ImGuiLayer::~ImGuiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::begin(std::optional<double> fixedDeltaTime, bool ignoreMouse) {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGuiIO& io = ImGui::GetIO();
    // The UI's clock only (blinking, double clicks, the demo's animation): ImGui asserts on a
    // step of 0, which a --dt under float's range becomes, and on an infinite one.
    if (fixedDeltaTime)
        io.DeltaTime = float(std::clamp(*fixedDeltaTime, kMinUiStep, kMaxUiStep));
    if (ignoreMouse) {
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        for (bool& down : io.MouseDown)
            down = false;
        io.MouseWheel = io.MouseWheelH = 0.0f;
    }
    ImGui::NewFrame();
}

void ImGuiLayer::finish() {
    ImGui::Render();
}

void ImGuiLayer::draw() {
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace sg::viewer
