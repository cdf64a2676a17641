// A chain one million nodes deep: nothing in the tree recurses, so creating, updating, querying,
// reparenting and destroying it all work (and quickly: the walks are loops over arrays).

#include <gtest/gtest.h>

#include <cstddef>

#include "scene/scene_reference.hpp"
#include "sg/core/error.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {
namespace {

TEST(TransformDeepChain, MillionDeepChain) {
    constexpr int kDepth = 1'000'000;
    TransformTree tree;
    tree.reserve(kDepth);
    Transform top = tree.create("Top");
    top.setLocalPosition({0, 1, 0});
    Transform middle, bottom = top;
    for (int depth = 2; depth <= kDepth; ++depth) {
        bottom = tree.create(depth == kDepth / 2 ? "Middle"
                             : depth == kDepth   ? "Bottom"
                                                 : "",
                             bottom);
        bottom.setLocalPosition({0, 1, 0});  // integer sums stay exact in float below 2^24
        if (depth == kDepth / 2)
            middle = bottom;
    }
    ASSERT_EQ(tree.size(), std::size_t(kDepth));

    // Query before any update: composed along the whole chain.
    EXPECT_EQ(bottom.position(), glm::vec3(0, kDepth, 0));
    tree.update();
    EXPECT_FALSE(tree.lastUpdateStats().relayout);  // created depth-first: no rebuild needed
    EXPECT_EQ(tree.lastUpdateStats().recomputed, std::size_t(kDepth));
    EXPECT_EQ(bottom.position(), glm::vec3(0, kDepth, 0));
    EXPECT_EQ(middle.position(), glm::vec3(0, kDepth / 2, 0));
    EXPECT_TRUE(bottom.isChildOf(top));
    EXPECT_TRUE(bottom.isChildOf(middle));
    EXPECT_FALSE(middle.isChildOf(bottom));
    EXPECT_EQ(bottom.root(), top);
    EXPECT_EQ(tree.find("Top").find("Middle"), Transform());  // only direct children

    // Turn the top: the whole chain swings, O(1) to record, one pass to update.
    // (float's cos(90 degrees) is 4e-8, not 0: over a million steps that is 0.04 of drift.)
    top.setLocalRotation(glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 0, 1)));
    const glm::dvec3 swung(-(kDepth - 1), 1, 0);
    EXPECT_LT(glm::distance(glm::dvec3(bottom.position()), swung), 0.5);
    tree.update();
    EXPECT_LT(glm::distance(glm::dvec3(bottom.position()), swung), 0.5);
    EXPECT_TRUE(test::sameRotation(bottom.rotation(), glm::dquat(top.localRotation())));

    // Cut the chain in the middle, keeping the world: a structural edit and a deep relayout.
    // The bottom's y (about 1) is 500,000 times the middle's cos(90 degrees) in float, so an ulp
    // of the middle's new local rotation moves it by some 0.06: kept is the position as a whole,
    // to float's precision of its length (1e6).
    const glm::vec3 before = bottom.position();
    const auto kept = [&] {
        return glm::distance(glm::dvec3(bottom.position()), glm::dvec3(before)) <=
               1e-6 * glm::length(glm::dvec3(before));
    };
    middle.setParent({}, true);
    EXPECT_TRUE(kept()) << glm::to_string(bottom.position()) << " vs " << glm::to_string(before);
    EXPECT_FALSE(bottom.isChildOf(top));  // answered by walking: the layout is stale
    tree.update();
    EXPECT_TRUE(tree.lastUpdateStats().relayout);
    EXPECT_TRUE(kept()) << glm::to_string(bottom.position()) << " vs " << glm::to_string(before);
    EXPECT_EQ(tree.rootCount(), 2u);
    std::size_t count = 0;
    for (Transform t : tree.hierarchyOrder(middle))
        count += t ? 1 : 0;
    EXPECT_EQ(count, std::size_t(kDepth / 2 + 1));

    // A cycle a million nodes long is still refused.
    EXPECT_EQ(test::errorMessage([&] { middle.setParent(bottom); }, ErrorCode::HierarchyCycle),
              "Transform::setParent(): would create a cycle: 'Middle' is an ancestor of "
              "'Bottom'");

    // Join it back below the other half, then destroy everything from the top.
    Transform lastOfTop = top;
    while (lastOfTop.childCount() > 0)
        lastOfTop = lastOfTop.child(0);
    middle.setParent(lastOfTop, false);
    tree.update();
    EXPECT_EQ(bottom.root(), top);

    // Children of the bottom node detached: each keeps its world, read from the bottom's once
    // (not a walk up the million nodes per child).
    for (int i = 0; i < 1000; ++i)
        tree.create("Leaf", bottom).setLocalPosition({1, 0, 0});
    const glm::vec3 leafWorld = bottom.child(999).position();
    bottom.detachChildren();
    EXPECT_EQ(tree.rootCount(), 1001u);
    EXPECT_EQ((*tree.roots().begin()).name(), "Top");
    EXPECT_EQ(tree.find("Leaf").position(), leafWorld);
    tree.update();
    for (Transform leaf = tree.find("Leaf"); leaf; leaf = tree.find("Leaf"))
        tree.destroy(leaf);
    tree.destroy(top);
    EXPECT_EQ(tree.size(), 0u);
    EXPECT_FALSE(bottom.alive());
    tree.update();
}

}  // namespace
}  // namespace sg
