#include "imgui_layer.hpp"

#include <algorithm>
#include <cfloat>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "sg/core/error.hpp"

namespace sg::viewer {

namespace {
ImGuiLayer* current = nullptr;         // the layer GLFW's key callback feeds
constexpr double kMinUiStep = 1e-6;    // seconds
constexpr double kMaxUiStep = 3600.0;  // seconds
}  // namespace

ImGuiLayer::ImGuiLayer(GLFWwindow* window, float uiScale) : window_(window), uiScale_(uiScale) {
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
    // install_callbacks: ImGui installs its mouse, scroll, character and focus callbacks (and
    // chains to none of the window's: the window has only key and drop ones, and ImGui leaves
    // drops alone). Its key callback is then replaced by relayKey, which calls the window's and
    // ImGui's itself, so that ImGui's alone can be held back.
    windowKeyCallback_ = glfwSetKeyCallback(window, nullptr);
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true) || !ImGui_ImplOpenGL3_Init("#version 330")) {
        glfwSetKeyCallback(window, windowKeyCallback_);
        ImGui::DestroyContext();
        throw Error(ErrorCode::Unsupported,
                    "ImGuiLayer::ImGuiLayer(): Dear ImGui's GLFW or OpenGL 3 back end failed");
    }
    current = this;
    glfwSetKeyCallback(window, relayKey);
}

ImGuiLayer::~ImGuiLayer() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();  // puts back the callbacks it replaced (none for keys)
    glfwSetKeyCallback(window_, windowKeyCallback_);
    current = nullptr;
    ImGui::DestroyContext();
}

void ImGuiLayer::relayKey(GLFWwindow* window, int key, int scancode, int action, int mods) {
    if (current == nullptr)
        return;
    if (current->windowKeyCallback_ != nullptr)
        current->windowKeyCallback_(window, key, scancode, action, mods);
    if (const std::optional<KeyRelay::Event> now =
            current->keys_.onEvent({key, scancode, action, mods})) {
        ImGui_ImplGlfw_KeyCallback(window, now->key, now->scancode, now->action, now->mods);
    }
}

void ImGuiLayer::begin(std::optional<double> fixedDeltaTime, bool ignoreMouse) {
    for (const KeyRelay::Event& release : keys_.beginFrame())
        ImGui_ImplGlfw_KeyCallback(window_, release.key, release.scancode, release.action,
                                   release.mods);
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
