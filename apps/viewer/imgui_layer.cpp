#include "imgui_layer.hpp"

#include <cfloat>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "sg/core/error.hpp"

namespace sg::viewer {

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
    if (fixedDeltaTime)
        io.DeltaTime = float(*fixedDeltaTime);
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
