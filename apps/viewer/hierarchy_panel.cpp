// The hierarchy panel: the scene's nodes as a tree, in sibling order, with the selection. A node
// picked in the view opens the tree down to it and scrolls it into sight. Only the rows in sight
// are drawn (hierarchy_rows.hpp), so large scenes cost the UI little.
#include <algorithm>
#include <string>
#include <unordered_set>

#include <imgui.h>

#include "hierarchy_rows.hpp"
#include "panels.hpp"
#include "sg/behaviours/behaviour.hpp"
#include "ui_fields.hpp"

namespace sg::viewer {

namespace {

// What hangs on a node, after its name: its components and its behaviours' types.
std::string badges(Scene& scene, const Transform& node) {
    std::string text;
    const TransformHandle h = node.handle();
    if (scene.meshes().find(h) != nullptr)
        text += " [mesh]";
    if (scene.cameras().find(h) != nullptr)
        text += " [camera]";
    if (scene.lights().find(h) != nullptr)
        text += " [light]";
    const char* separator = " [";
    for (const Behaviour* behaviour : scene.behavioursOf(node)) {
        text += separator;
        text += behaviour->typeName();
        separator = ", ";
    }
    if (*separator == ',')
        text += ']';
    return text;
}

// One row: the node's tree item at its depth, its click and its arrow.
void drawRow(ViewerSession& session, Scene& scene, const HierarchyRow& row, int maxIndentSteps,
             bool selected, bool reveal, std::unordered_set<TransformHandle>& collapsed) {
    const Transform& n = row.node;
    // The rows indent themselves (no TreePush), so each can be drawn alone, as clipping needs.
    ImGuiTreeNodeFlags flags =
        ImGuiTreeNodeFlags_OpenOnArrow | ImGuiTreeNodeFlags_OpenOnDoubleClick |
        ImGuiTreeNodeFlags_SpanAvailWidth | ImGuiTreeNodeFlags_NoTreePushOnOpen;
    if (!row.hasChildren)
        flags |= ImGuiTreeNodeFlags_Leaf;
    if (selected)
        flags |= ImGuiTreeNodeFlags_Selected;
    const TransformHandle h = n.handle();
    const float indent =
        float(indentSteps(row.depth, maxIndentSteps)) * ImGui::GetStyle().IndentSpacing;
    if (indent > 0.0f)
        ImGui::Indent(indent);
    ImGui::PushID(int(h.index));
    ImGui::PushID(int(h.generation));
    ImGui::SetNextItemOpen(!collapsed.contains(h), ImGuiCond_Always);
    const std::string label = depthPrefix(row.depth, maxIndentSteps) + n.name() + badges(scene, n);
    ImGui::TreeNodeEx("node", flags, "%s", label.c_str());
    // A row cut off at the panel's edge shows in full under the mouse, wrapped: a glTF node's
    // long name ran off the screen in one line.
    if (ImGui::GetTreeNodeToLabelSpacing() + ImGui::CalcTextSize(label.c_str()).x >
        ImGui::GetItemRectSize().x) {
        wholeTextOnHover(label);
    }
    if (ImGui::IsItemToggledOpen()) {
        if (!collapsed.erase(h))
            collapsed.insert(h);
    } else if (ImGui::IsItemClicked()) {
        session.select(n);
    }
    if (reveal && selected)
        ImGui::SetScrollHereY();
    ImGui::PopID();
    ImGui::PopID();
    if (indent > 0.0f)
        ImGui::Unindent(indent);
}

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
    state.collapsed.followScene(session.sceneGeneration(), session.scenePath());
    std::unordered_set<TransformHandle>& collapsed = state.collapsed.handles();
    ImGui::TextDisabled("%s", session.scenePath().filename().string().c_str());
    const Transform selected = session.selected();
    const bool reveal = selected != state.lastSelected;  // a new selection: open down to it
    state.lastSelected = selected;
    if (reveal && selected) {
        for (Transform a = selected.parent(); a; a = a.parent())
            collapsed.erase(a.handle());
    }
    buildHierarchyRows(scene.transforms(), collapsed, state.rows);
    ImGuiListClipper clipper;
    clipper.Begin(int(state.rows.size()));
    int selectedRow = -1;
    if (reveal && selected) {
        for (std::size_t i = 0; i < state.rows.size() && selectedRow < 0; ++i) {
            if (state.rows[i].node == selected)
                selectedRow = int(i);
        }
        if (selectedRow >= 0)
            clipper.ForceDisplayRangeByIndices(selectedRow, selectedRow + 1);
    }
    const int maxIndentSteps =
        std::max(2, int(0.5f * ImGui::GetContentRegionAvail().x / ImGui::GetStyle().IndentSpacing));
    while (clipper.Step()) {
        for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const HierarchyRow& row = state.rows[std::size_t(i)];
            drawRow(session, scene, row, maxIndentSteps, row.node == selected, reveal, collapsed);
        }
    }
    // A click on empty space below the tree clears the selection; one on the title bar (to move
    // the panel) or an edge (to resize it) does not.
    if (clickedOnEmptyContent())
        session.select(Transform());
    ImGui::End();
}

}  // namespace sg::viewer
