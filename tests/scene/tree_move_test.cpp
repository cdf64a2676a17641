// Moving a TransformTree: the moved-from tree is a usable empty tree, and no handle, old or new,
// ever matches a node it was not handed out for (generations across moves).

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "scene/scene_reference.hpp"
#include "sg/core/error.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {
namespace {

using test::errorMessage;

const std::string kGone = "the node is gone: its TransformTree was moved from or assigned to";

std::vector<std::string> rootNames(TransformTree& tree) {
    std::vector<std::string> out;
    for (Transform t : tree.roots())
        out.push_back(t.name());
    return out;
}

TEST(TransformTreeMove, MovedFromTreeIsAnEmptyTree) {
    TransformTree a;
    Transform old = a.create("Old");
    a.create("Child", old);
    TransformTree b(std::move(a));
    EXPECT_EQ(a.size(), 0u);
    EXPECT_EQ(a.rootCount(), 0u);
    EXPECT_TRUE(rootNames(a).empty());
    EXPECT_FALSE(a.find("Old"));
    EXPECT_TRUE(a.hierarchyOrder().begin() == a.hierarchyOrder().end());
    a.update();
    a.updateAll();
    a.clearChanged();
    // Usable again: the new node is not the old one.
    Transform fresh = a.create("New");
    Transform child = a.create("Kid", fresh);
    child.setLocalPosition({1, 2, 3});
    fresh.setLocalPosition({10, 0, 0});
    a.update();
    EXPECT_EQ(child.position(), glm::vec3(11, 2, 3));
    EXPECT_EQ(a.find("New/Kid"), child);
    EXPECT_EQ(rootNames(a), (std::vector<std::string>{"New"}));
    EXPECT_EQ(fresh.handle(), (TransformHandle{1, 2}));  // above 1, the largest it handed out
    EXPECT_NE(fresh, old);
    // The moved nodes live on in b, their handles with them.
    EXPECT_EQ(b.get(old.handle()).name(), "Old");
    EXPECT_EQ(b.find("Old/Child").parent().name(), "Old");
}

// Transforms point at the tree they came from: after a move they are stale there, with a message
// that says why, through any call.
TEST(TransformTreeMove, HandlesIntoAMovedFromTreeAreStale) {
    TransformTree a;
    Transform old = a.create("Old");
    TransformTree b(std::move(a));
    EXPECT_FALSE(old.alive());
    EXPECT_EQ(errorMessage([&] { (void)old.position(); }, ErrorCode::StaleHandle),
              "Transform::position(): stale handle (slot 1, generation 1): " + kGone);
    EXPECT_EQ(errorMessage([&] { a.destroy(old); }, ErrorCode::StaleHandle),
              "TransformTree::destroy(): stale handle (slot 1, generation 1): " + kGone);
    Transform reborn = a.create("Reborn");  // slot 1 again, under another generation
    EXPECT_EQ(errorMessage([&] { old.setName("X"); }, ErrorCode::StaleHandle),
              "Transform::setName(): stale handle (slot 1, generation 1): " + kGone);
    EXPECT_EQ(reborn.name(), "Reborn");
    // Later destroys of the new nodes say what they always said.
    a.destroy(reborn);
    EXPECT_EQ(errorMessage([&] { (void)reborn.name(); }, ErrorCode::StaleHandle),
              "Transform::name(): stale handle (slot 1, generation 2): the node was destroyed");
}

// Starting over by assignment: the old handles must not reach the new nodes, which reuse slots.
TEST(TransformTreeMove, AssignedOverHandlesDoNotAliasTheNewNodes) {
    TransformTree tree;
    Transform wheel = tree.create("Wheel");
    const TransformHandle raw = wheel.handle();
    tree = TransformTree();
    Transform camera = tree.create("Camera");
    EXPECT_NE(wheel, camera);
    EXPECT_EQ(camera.handle().index, wheel.handle().index);
    EXPECT_FALSE(wheel.alive());
    EXPECT_FALSE(tree.contains(raw));
    EXPECT_EQ(errorMessage(
                  [&] {
                      wheel.setLocalPosition({9, 9, 9});
                  },
                  ErrorCode::StaleHandle),
              "Transform::setLocalPosition(): stale handle (slot 1, generation 1): " + kGone);
    EXPECT_EQ(errorMessage([&] { tree.get(raw); }, ErrorCode::StaleHandle),
              "TransformTree::get(): stale handle (slot 1, generation 1): " + kGone);
    EXPECT_EQ(camera.localPosition(), glm::vec3(0));
}

// b = std::move(a): b's old handles never match a's nodes, whichever slots those have; a's nodes
// take new generations in b (a raw handle of a is stale there), and a starts over above its own.
TEST(TransformTreeMove, MoveAssignmentRaisesTheIncomingGenerations) {
    TransformTree a, b;
    Transform a1 = a.create("A1");
    Transform a2 = a.create("A2", a1);
    a.destroy(a.create("Freed"));  // a free slot (3) at generation 2
    std::vector<TransformHandle> oldOfB;
    for (int i = 0; i < 4; ++i)
        oldOfB.push_back(b.create("B" + std::to_string(i)).handle());
    b.destroy(b.get(oldOfB[0]));  // slot 1 of b has reached generation 2
    const std::vector<TransformHandle> rawOfA = {a1.handle(), a2.handle()};
    b = std::move(a);
    for (const TransformHandle& h : oldOfB)
        EXPECT_FALSE(b.contains(h)) << h.index;
    for (const TransformHandle& h : rawOfA)
        EXPECT_FALSE(b.contains(h)) << h.index;
    const Transform moved = b.find("A1/A2");
    EXPECT_EQ(moved.handle(), (TransformHandle{2, 2}));  // 1 + the largest b handed out, 1
    EXPECT_EQ(errorMessage([&] { b.get(oldOfB[1]); }, ErrorCode::StaleHandle),
              "TransformTree::get(): stale handle (slot 2, generation 1): " + kGone);
    // The free slot and the new ones are above b's old generations too.
    EXPECT_EQ(b.create("Again").handle(), (TransformHandle{3, 3}));
    EXPECT_EQ(b.create("New").handle(), (TransformHandle{4, 2}));
    for (const TransformHandle& h : oldOfB)
        EXPECT_FALSE(b.contains(h)) << h.index;
    // a starts over above what it handed out.
    EXPECT_EQ(a.create("Fresh").handle(), (TransformHandle{1, 2}));
    // A destination that never handed out a handle keeps the incoming ones valid.
    TransformTree c;
    c = std::move(b);
    EXPECT_EQ(c.get(moved.handle()).name(), "A2");
    // Assigning a tree to itself changes nothing.
    TransformTree& same = c;
    c = std::move(same);
    EXPECT_EQ(c.get(moved.handle()).name(), "A2");
}

// A tree's helper threads go with its nodes; the moved-from tree and an assigned-over one start
// their own when they need them, and every update still gives the one-thread bits.
TEST(TransformTreeMove, HelperThreadsGoWithTheNodes) {
    const TransformUpdateOptions threaded{2, 64, 0};  // two threads from 128 matrices
    const auto build = [&](TransformTree& tree, float x) {
        tree.setUpdateOptions(threaded);
        Transform parent = tree.create("Parent");
        for (int i = 0; i < 1000; ++i)
            tree.create("N" + std::to_string(i), parent).setLocalPosition({float(i), 0, 0});
        parent.setLocalPosition({x, 0, 0});
        tree.update();
        return tree.find("Parent/N999");
    };
    TransformTree a;
    build(a, 1);
    TransformTree b(std::move(a));
    EXPECT_EQ(a.updateOptions().maxThreads, 2u);
    EXPECT_EQ(build(a, 2).position(), glm::vec3(1001, 0, 0));
    b.find("Parent").setLocalPosition({3, 0, 0});
    b.update();
    EXPECT_EQ(b.find("Parent/N999").position(), glm::vec3(1002, 0, 0));
    b = std::move(a);  // b's threads stop, a's come
    b.find("Parent").setLocalPosition({4, 0, 0});
    b.updateAll();
    EXPECT_EQ(b.find("Parent/N999").position(), glm::vec3(1003, 0, 0));
    EXPECT_EQ(build(a, 5).position(), glm::vec3(1004, 0, 0));
}

// A tree whose one node, "Node", has generation 2^(rounds + 1) - 1: each round moves the tree
// out, creates a node in the moved-from tree (so that it hands out one more generation) and
// moves the tree back over it, which doubles the generation and adds one.
TransformTree doubled(int rounds) {
    TransformTree tree;
    tree.create("Node");
    for (int i = 0; i < rounds; ++i) {
        TransformTree kept(std::move(tree));
        tree.create("Placeholder");
        tree = std::move(kept);
    }
    return tree;
}

// Raised past 2^32 - 1, a live node's generation stops there and a free slot is retired; a
// moved-from tree that had handed out 2^32 - 1 has no generation left for a new slot.
TEST(TransformTreeMove, GenerationsThatWouldPassTheLastOneStopOrRetire) {
    TransformTree low = doubled(30);
    TransformTree high = doubled(30);
    EXPECT_EQ(high.find("Node").handle(), (TransformHandle{1, 0x7fffffffu}));
    // In high, slot 1 holds a live node and slot 2 is free, both at generation 2^31 + 1.
    high.destroy(high.find("Node"));
    high.destroy(high.create("A"));
    high.create("Live");
    high.destroy(high.create("B"));
    high.destroy(high.create("B"));
    low = std::move(high);  // raised by 2^31 - 1, the largest generation low handed out
    Transform live = low.find("Live");
    EXPECT_EQ(live.handle(), (TransformHandle{1, 0xffffffffu}));
    EXPECT_EQ(low.create("Next").handle(), (TransformHandle{3, 0xfffffffeu}));  // slot 2 retired
    low.destroy(live);
    EXPECT_EQ(errorMessage([&] { (void)live.name(); }, ErrorCode::StaleHandle),
              "Transform::name(): stale handle (slot 1, generation 4294967295): the node was "
              "destroyed and its slot retired (its generation count wrapped)");
    TransformTree other(std::move(low));
    EXPECT_EQ(errorMessage([&] { low.create("More"); }, ErrorCode::OutOfRange),
              "TransformTree::create(): the tree has no generation left for a new slot (it was "
              "moved from or assigned to after handing out generation 4294967295)");
    EXPECT_EQ(low.size(), 0u);
    EXPECT_EQ(other.find("Next").name(), "Next");
}

}  // namespace
}  // namespace sg
