// apps/viewer/hierarchy_rows.hpp: the rows of the hierarchy panel, one per node on show.
//
// The panel draws only the rows that fit in its window (ImGuiListClipper), so that a scene of
// 100,000 nodes costs the UI what 40 rows cost; for that it needs the rows as a list. They are
// the tree in preorder (parents first, siblings in order) without the subtrees of collapsed
// nodes, each with its depth. Built without recursion, in one pass over the hierarchy order.
#pragma once

#include <string>
#include <unordered_set>
#include <vector>

#include "sg/scene/transform_tree.hpp"

namespace sg::viewer {

struct HierarchyRow {
    Transform node;
    int depth = 0;  // 0 for a root
    bool hasChildren = false;
};

// How far a row is indented, in indent steps, and the depth its label states when that is not
// all of it: past maxSteps (what half the panel's width holds) the indent stops growing, so that
// a row 256 levels deep stays in the panel; its label then starts with its depth, "(256) ".
int indentSteps(int depth, int maxSteps);
std::string depthPrefix(int depth, int maxSteps);  // empty when the indent shows the whole depth

// Replaces `rows` with the rows of `tree` when the nodes in `collapsed` are closed (a collapsed
// node has its row; its descendants have none).
void buildHierarchyRows(TransformTree& tree, const std::unordered_set<TransformHandle>& collapsed,
                        std::vector<HierarchyRow>& rows);

}  // namespace sg::viewer
