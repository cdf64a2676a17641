// TransformTree::setLocalPoses(): the same result as one setLocalPositionAndRotation() per pose,
// bit for bit, and the same checks, each naming the pose's index.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "scene/scene_reference.hpp"
#include "sg/core/error.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {
namespace {

using test::errorMessage;
using Pose = TransformTree::LocalPose;

// A balanced tree of `count` nodes (4 children each), named n0, n1, ...
std::vector<Transform> posesTree(TransformTree& tree, int count) {
    std::vector<Transform> nodes;
    for (int i = 0; i < count; ++i) {
        const Transform parent = i == 0 ? Transform() : nodes[std::size_t((i - 1) / 4)];
        nodes.push_back(tree.create("n" + std::to_string(i), parent));
    }
    tree.update();
    tree.clearChanged();
    return nodes;
}

TEST(LocalPoses, MatchOneSetterCallPerPoseBitForBit) {
    // 300 poses, past the distances the batch requests data ahead at, some nodes twice (the
    // last pose wins) and rotations not of unit length (normalized as the setter does).
    TransformTree batched, oneByOne;
    const std::vector<Transform> a = posesTree(batched, 500);
    std::vector<Transform> b = posesTree(oneByOne, 500);
    std::mt19937 random(7);
    std::uniform_int_distribution<int> pick(0, 499);
    std::uniform_real_distribution<float> value(-2.0f, 2.0f);
    std::vector<Pose> poses;
    for (int k = 0; k < 300; ++k) {
        const int i = pick(random);
        const glm::vec3 position(value(random), value(random), value(random));
        const glm::quat rotation = quatXYZW(value(random), value(random), value(random), 1.5f);
        poses.push_back({a[std::size_t(i)].handle(), position, rotation});
        b[std::size_t(i)].setLocalPositionAndRotation(position, rotation);
    }
    batched.setLocalPoses(poses);
    batched.update();
    oneByOne.update();
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].localPosition(), b[i].localPosition()) << i;
        ASSERT_EQ(a[i].localRotation(), b[i].localRotation()) << i;
        ASSERT_EQ(a[i].worldAffine(), b[i].worldAffine()) << i;
        ASSERT_EQ(a[i].hasChanged(), b[i].hasChanged()) << i;
    }
}

TEST(LocalPoses, AnEmptyListMovesNothing) {
    TransformTree tree;
    posesTree(tree, 3);
    tree.setLocalPoses({});
    tree.update();
    EXPECT_EQ(tree.lastUpdateStats().recomputed, 0u);
}

TEST(LocalPoses, ABadPoseIsNamedByItsIndexAfterThoseBeforeItAreApplied) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const glm::vec3 moved(1, 2, 3);
    struct Row {
        const char* name;
        Pose bad;  // its node: n2, unless the row says otherwise
        ErrorCode code;
        const char* message;
    };
    TransformTree tree;
    std::vector<Transform> nodes = posesTree(tree, 30);
    Transform gone = tree.create("gone");
    const TransformHandle destroyed = gone.handle();
    tree.destroy(gone);
    const TransformHandle n2 = nodes[2].handle();
    const Row rows[] = {
        {"non-finite position",
         {n2, {nan, 0, 0}, glm::quat(1, 0, 0, 0)},
         ErrorCode::NonFinite,
         "TransformTree::setLocalPoses(): non-finite value (nan, 0, 0) for 'n2' (pose 20)"},
        {"zero rotation",
         {n2, moved, glm::quat(0, 0, 0, 0)},
         ErrorCode::ZeroVector,
         "TransformTree::setLocalPoses(): zero quaternion (0, 0, 0, 0) for 'n2' (pose 20)"},
        {"destroyed node",
         {destroyed, moved, glm::quat(1, 0, 0, 0)},
         ErrorCode::StaleHandle,
         "TransformTree::setLocalPoses(), pose 20: stale handle (slot 31, generation 1): the node "
         "was destroyed"},
        {"never created",
         {{100000, 1}, moved, glm::quat(1, 0, 0, 0)},
         ErrorCode::StaleHandle,
         "TransformTree::setLocalPoses(), pose 20: invalid handle (slot 100000, generation 1): no "
         "such node was ever created"},
        {"null handle",
         {{}, moved, glm::quat(1, 0, 0, 0)},
         ErrorCode::StaleHandle,
         "TransformTree::setLocalPoses(), pose 20: null handle"},
    };
    for (const Row& row : rows) {
        // Poses 0-19 move n3..n22 to `moved`, pose 20 is bad, poses 21-29 would move n23..n29.
        for (Transform& node : nodes)
            node.setLocalPosition({0, 0, 0});
        std::vector<Pose> poses;
        for (std::size_t i = 0; i < 30; ++i)
            poses.push_back({nodes[i < 20 ? 3 + i : i].handle(), moved, glm::quat(1, 0, 0, 0)});
        poses[20] = row.bad;
        EXPECT_EQ(errorMessage([&] { tree.setLocalPoses(poses); }, row.code), row.message)
            << row.name;
        EXPECT_EQ(nodes[22].localPosition(), moved) << row.name << ": the pose before is applied";
        EXPECT_EQ(nodes[23].localPosition(), glm::vec3(0)) << row.name << ": the one after is not";
        EXPECT_EQ(nodes[2].localPosition(), glm::vec3(0)) << row.name << ": the bad one is not";
    }
}

}  // namespace
}  // namespace sg
