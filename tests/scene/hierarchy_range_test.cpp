// HierarchyRange: a loop over hierarchyOrder() whose body edits the hierarchy throws at its next
// step instead of walking stale indices; one that only moves nodes runs to the end.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "scene/scene_reference.hpp"
#include "sg/core/error.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {
namespace {

using test::errorMessage;

const char* const kRelaidOut =
    "HierarchyRange::iterator: the TransformTree was relaid out during the loop (a node was "
    "created, destroyed, reparented or reordered after hierarchyOrder()); collect the nodes "
    "first, then change the tree";

// A, with children B (child C) and D, and a second root E: A B C D E in hierarchy order.
struct RangeTree {
    TransformTree tree;
    Transform a = tree.create("A");
    Transform b = tree.create("B", a);
    Transform c = tree.create("C", b);
    Transform d = tree.create("D", a);
    Transform e = tree.create("E");
};

struct EditCase {
    const char* name;
    std::function<void(RangeTree&)> edit;  // done on the loop's visit to B
};

void PrintTo(const EditCase& c, std::ostream* os) {
    *os << c.name;
}

class HierarchyRangeEdits : public ::testing::TestWithParam<EditCase> {};

// Each edit would relayout the arrays under the loop (at once, or at the next update() or
// hierarchyOrder()); the step after it throws, so the loop saw A and B only.
TEST_P(HierarchyRangeEdits, ThrowAtTheNextStep) {
    RangeTree t;
    std::vector<std::string> seen;
    const auto loop = [&] {
        for (Transform node : t.tree.hierarchyOrder()) {
            seen.push_back(node.name());
            if (node == t.b)
                GetParam().edit(t);
        }
    };
    EXPECT_EQ(errorMessage(loop, ErrorCode::InvalidArgument), kRelaidOut);
    EXPECT_EQ(seen, (std::vector<std::string>{"A", "B"}));
}

INSTANTIATE_TEST_SUITE_P(
    HierarchyRange, HierarchyRangeEdits,
    ::testing::Values(
        EditCase{"ReparentD", [](RangeTree& t) { t.d.setParent(t.e); }},
        EditCase{"ReparentItself", [](RangeTree& t) { t.b.setParent({}); }},
        EditCase{"SetSiblingIndex", [](RangeTree& t) { t.d.setSiblingIndex(0); }},
        EditCase{"SetAsLastSibling", [](RangeTree& t) { t.b.setAsLastSibling(); }},
        EditCase{"DetachChildren", [](RangeTree& t) { t.b.detachChildren(); }},
        // Under B, in the middle of the preorder: the layout goes stale.
        EditCase{"CreateInTheMiddle", [](RangeTree& t) { t.tree.create("B2", t.b); }},
        // A new last root keeps the layout, but it counts all the same: whether an edit is
        // allowed does not hang on where its node lands.
        EditCase{"CreateAtTheEnd", [](RangeTree& t) { t.tree.create("F"); }},
        EditCase{"DestroyTheCurrentNode", [](RangeTree& t) { t.tree.destroy(t.b); }},
        EditCase{"DestroyALaterNode", [](RangeTree& t) { t.tree.destroy(t.d); }},
        // The edit and the relayout both inside the body: the order is now A D E B C, and
        // without the check the loop went on at index 3 through E, B again and C (never D).
        EditCase{"ReparentThenUpdate",
                 [](RangeTree& t) {
                     t.b.setParent(t.e);
                     t.tree.update();
                 }}),
    [](const auto& info) { return std::string(info.param.name); });

// Dereferencing after the edit throws too (the current node may be a hole by then).
TEST(HierarchyRange, DereferenceAfterAnEditThrows) {
    RangeTree t;
    HierarchyRange range = t.tree.hierarchyOrder();
    auto it = range.begin();
    EXPECT_EQ((*it).name(), "A");
    t.tree.destroy(t.a);
    EXPECT_EQ(errorMessage([&] { (void)*it; }, ErrorCode::InvalidArgument), kRelaidOut);
    EXPECT_EQ(errorMessage([&] { ++it; }, ErrorCode::InvalidArgument), kRelaidOut);
    // A range made before the edit is stale as a whole; a new one walks what is left.
    EXPECT_EQ(errorMessage([&] { (void)range.begin(); }, ErrorCode::InvalidArgument), kRelaidOut);
    std::vector<std::string> left;
    for (Transform node : t.tree.hierarchyOrder())
        left.push_back(node.name());
    EXPECT_EQ(left, (std::vector<std::string>{"E"}));
}

// Moves, world reads and update() leave the layout alone: the loop runs to the end.
TEST(HierarchyRange, MovingNodesInTheLoopIsFine) {
    RangeTree t;
    std::vector<std::string> seen;
    for (Transform node : t.tree.hierarchyOrder()) {
        seen.push_back(node.name());
        node.translate({1, 0, 0});
        node.rotate({0, 1, 0}, 0.5f);
        node.setLocalScale({2, 2, 2});
        (void)node.position();
        t.tree.update();
        (void)t.tree.hierarchyOrder(node);  // a nested range does not relayout a current layout
    }
    EXPECT_EQ(seen, (std::vector<std::string>{"A", "B", "C", "D", "E"}));
    // C went 1 along its own x, turned by A and B: 0.5 rad, then 1 rad about y.
    EXPECT_NEAR(t.c.position().x, 1 + std::cos(0.5) + std::cos(1.0), 1e-5);
}

// Collecting first, as the message says, then editing: the documented way.
TEST(HierarchyRange, CollectingFirstThenEditingWorks) {
    RangeTree t;
    std::vector<Transform> nodes;
    for (Transform node : t.tree.hierarchyOrder())
        nodes.push_back(node);
    for (Transform node : nodes) {
        if (node.alive() && node.name() != "E")
            node.setParent(t.e);
    }
    std::vector<std::string> order;
    for (Transform node : t.tree.hierarchyOrder())
        order.push_back(node.name());
    EXPECT_EQ(order, (std::vector<std::string>{"E", "A", "B", "C", "D"}));
}

// A range over a tree that has since been moved from is stale: the nodes went with the move.
TEST(HierarchyRange, MovingTheTreeMakesItsRangesStale) {
    RangeTree t;
    HierarchyRange range = t.tree.hierarchyOrder();
    TransformTree other = std::move(t.tree);
    EXPECT_EQ(errorMessage([&] { (void)range.begin(); }, ErrorCode::InvalidArgument), kRelaidOut);
}

}  // namespace
}  // namespace sg
