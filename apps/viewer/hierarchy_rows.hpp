// apps/viewer/hierarchy_rows.hpp: the rows of the hierarchy panel, one per node on show.
//
// The panel draws only the rows that fit in its window (ImGuiListClipper), so that a scene of
// 100,000 nodes costs the UI what 40 rows cost; for that it needs the rows as a list. They are
// the tree in preorder (parents first, siblings in order) without the subtrees of collapsed
// nodes, each with its depth. Built without recursion, in one pass over the hierarchy order.
#pragma once

#include <unordered_set>
#include <vector>

#include "sg/scene/transform_tree.hpp"

namespace sg::viewer {

struct HierarchyRow {
    Transform node;
    int depth = 0;  // 0 for a root
    bool hasChildren = false;
};

// Replaces `rows` with the rows of `tree` when the nodes in `collapsed` are closed (a collapsed
// node has its row; its descendants have none).
void buildHierarchyRows(TransformTree& tree, const std::unordered_set<TransformHandle>& collapsed,
                        std::vector<HierarchyRow>& rows);

}  // namespace sg::viewer
