// The hierarchy panel: the scene's nodes as a tree, in sibling order, with the selection. A node
// picked in the view opens the tree down to it and scrolls it into sight.
#include <string>

#include <imgui.h>

#include "panels.hpp"

namespace sg::viewer {

namespace {

// What hangs on a node, in a few letters after its name.
std::string badges(Scene& scene, const Transform& node) {
    std::string text;
    const TransformHandle h = node.handle();
    if (scene.meshes().find(h) != nullptr)
        text += " [mesh]";
    if (scene.cameras().find(h) != nullptr)
        text += " [camera]";
    if (scene.lights().find(h) != nullptr)
        text += " [light]";
    if (!scene.behavioursOf(node).empty())
        text += " [" + std::to_string(scene.behavioursOf(node).size()) + " behaviour(s)]";
    return text;
}

struct TreeWalk {
    ViewerSession& session;
    Scene& scene;
    Transform selected;
    bool revealSelection;  // open the ancestors of the selection this frame

    void node(const Transform& n) {
        ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_OpenOnArrow |
                                   ImGuiTreeNodeFlags_OpenOnDoubleClick |
                                   ImGuiTreeNodeFlags_SpanAvailWidth;
        if (n.childCount() == 0)
            flags |= ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen;
        if (n == selected)
            flags |= ImGuiTreeNodeFlags_Selected;
        if (revealSelection && selected && selected != n && selected.isChildOf(n))
            ImGui::SetNextItemOpen(true);
        else
            ImGui::SetNextItemOpen(true, ImGuiCond_Once);  // everything open at first
        const TransformHandle h = n.handle();
        ImGui::PushID(int(h.index));
        ImGui::PushID(int(h.generation));
        const std::string label = n.name() + badges(scene, n);
        const bool open = ImGui::TreeNodeEx("node", flags, "%s", label.c_str());
        if (ImGui::IsItemClicked() && !ImGui::IsItemToggledOpen())
            session.select(n);
        if (revealSelection && n == selected)
            ImGui::SetScrollHereY();
        ImGui::PopID();
        ImGui::PopID();
        if (open && n.childCount() > 0) {
            for (Transform child : n.children())
                node(child);
            ImGui::TreePop();
        }
    }
};

}  // namespace

void drawHierarchyPanel(PanelContext& context, PanelState& state) {
    placeNextPanel(PanelSlot::Hierarchy, context);
    if (!ImGui::Begin("Hierarchy")) {
        ImGui::End();
        return;
    }
    ViewerSession& session = context.session;
    if (!session.hasScene()) {
        ImGui::TextDisabled("No scene open. Press 1-4 or drop a file here.");
        ImGui::End();
        return;
    }
    Scene& scene = session.scene();
    ImGui::TextDisabled("%s", session.scenePath().filename().string().c_str());
    const Transform selected = session.selected();
    TreeWalk walk{session, scene, selected, selected != state.lastSelected};
    state.lastSelected = selected;
    for (Transform root : scene.transforms().roots())
        walk.node(root);
    // A click on empty space below the tree clears the selection.
    if (ImGui::IsWindowHovered() && ImGui::IsMouseClicked(0) && !ImGui::IsAnyItemHovered())
        session.select(Transform());
    ImGui::End();
}

}  // namespace sg::viewer
