// The menu bar (File, View, Camera, Time), and drawPanels(), which draws every panel in order.
#include <string>

#include <imgui.h>

#include "asset_locator.hpp"
#include "panels.hpp"

namespace sg::viewer {

namespace {

// The first key bound to a command, as the help names it, for the menu's shortcut column.
const char* shortcut(ViewerCommand command) {
    for (const KeyBinding& binding : viewerKeyBindings()) {
        if (binding.command == command)
            return binding.keyLabel.data();  // the labels are literals, so NUL-terminated
    }
    return nullptr;
}

void commandItem(ViewerSession& session, const char* label, ViewerCommand command,
                 bool selected = false) {
    if (ImGui::MenuItem(label, shortcut(command), selected))
        session.run(command);
}

void fileMenu(ViewerSession& session, PanelState& state) {
    if (!ImGui::BeginMenu("File"))
        return;
    for (int i = 0; i < int(kLectureScenes.size()); ++i) {
        const auto command = ViewerCommand(int(ViewerCommand::OpenLecture1) + i);
        commandItem(session, kLectureScenes[std::size_t(i)].data(), command);
    }
    ImGui::Separator();
    commandItem(session, "Reset scene", ViewerCommand::ResetScene);
    commandItem(session, "Screenshot", ViewerCommand::Screenshot);
    ImGui::Separator();
    if (ImGui::MenuItem("Quit"))
        state.quit = true;
    ImGui::EndMenu();
}

void viewMenu(ViewerSession& session, PanelState& state) {
    if (!ImGui::BeginMenu("View"))
        return;
    ViewFlags& flags = session.flags();
    ImGui::MenuItem("Panels", nullptr, &flags.panels);
    ImGui::MenuItem("  Hierarchy", nullptr, &state.hierarchy, flags.panels);
    ImGui::MenuItem("  Inspector", nullptr, &state.inspector, flags.panels);
    ImGui::MenuItem("  Time", nullptr, &state.time, flags.panels);
    ImGui::MenuItem("  Stats", nullptr, &state.stats, flags.panels);
    ImGui::MenuItem("  Euler vs quaternion", nullptr, &state.interpolation, flags.panels);
    ImGui::Separator();
    commandItem(session, "Grid and axes", ViewerCommand::ToggleGrid, flags.grid);
    commandItem(session, "Wireframe", ViewerCommand::ToggleWireframe, flags.wireframe);
    ImGui::MenuItem("Gimbal rings", nullptr, &flags.gimbalRings);
    commandItem(session, "Help", ViewerCommand::ToggleHelp, flags.help);
    ImGui::EndMenu();
}

void cameraMenu(ViewerSession& session) {
    if (!ImGui::BeginMenu("Camera"))
        return;
    if (ImGui::MenuItem("Orbit camera", nullptr, session.usingOrbitCamera()))
        session.useOrbitCamera();
    commandItem(session, "Frame selection", ViewerCommand::FrameSelection);
    if (session.hasScene()) {
        ImGui::Separator();
        Scene& scene = session.scene();
        TransformTree& tree = scene.transforms();
        const bool mainCamera = !session.usingOrbitCamera() && session.sceneCamera().empty();
        // Not "Main camera": scenes made from Unity's have a node of that name (listed below).
        if (ImGui::MenuItem("Default (the scene's first camera)", nullptr, mainCamera))
            session.useSceneCamera("");
        for (const TransformHandle handle : scene.cameras().handles()) {
            if (!tree.contains(handle))
                continue;
            const std::string path = Transform(tree, handle).path();
            const bool current = !session.usingOrbitCamera() && session.sceneCamera() == path;
            if (ImGui::MenuItem(path.c_str(), nullptr, current))
                session.useSceneCamera(path);
        }
    }
    ImGui::EndMenu();
}

void timeMenu(ViewerSession& session) {
    if (!ImGui::BeginMenu("Time"))
        return;
    commandItem(session, "Pause", ViewerCommand::TogglePause, session.time().paused());
    commandItem(session, "Step one frame", ViewerCommand::SingleStep);
    commandItem(session, "Slower", ViewerCommand::Slower);
    commandItem(session, "Faster", ViewerCommand::Faster);
    ImGui::EndMenu();
}

}  // namespace

void drawMainMenu(PanelContext& context, PanelState& state) {
    if (!ImGui::BeginMainMenuBar())
        return;
    fileMenu(context.session, state);
    viewMenu(context.session, state);
    cameraMenu(context.session);
    timeMenu(context.session);
    ImGui::EndMainMenuBar();
}

void drawPanels(PanelContext& context, PanelState& state) {
    drawSceneOverlays(context, state.inspectorState);
    if (context.session.flags().ui)
        drawMainMenu(context, state);
    if (context.session.flags().ui && context.session.flags().panels) {
        if (state.hierarchy)
            drawHierarchyPanel(context, state);
        if (state.time)
            drawTimePanel(context);
        if (state.stats)
            drawStatsPanel(context);
        if (state.inspector)
            drawInspectorPanel(context, state.inspectorState);
        if (state.interpolation)
            drawInterpolationPanel(context, state.interpolationState);
    }
    if (context.session.flags().ui)
        drawStatusBar(context);
    if (context.session.flags().help)
        drawHelpOverlay(context);
}

}  // namespace sg::viewer
