// TransformTree::setLocalPoses(): many local edits in one call, their cache misses overlapped.
//
// An edit through a Transform costs two dependent misses in a tree larger than the caches: the
// node's slot (for its generation and dense index), then its dense record. One call at a time,
// the CPU cannot start the next edit's misses before this one's finish; in a loop over a known
// list it can be told to: each pass requests the slot of the pose kSlotsAhead places on, and the
// record of the pose kRecordsAhead places on (whose slot arrived meanwhile).
#include <string>

#include "scene/dirty_set.hpp"
#include "scene/value_checks.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {

namespace {

constexpr std::size_t kSlotsAhead = 16;
constexpr std::size_t kRecordsAhead = 8;

}  // namespace

void TransformTree::setLocalPoses(std::span<const LocalPose> poses) {
    constexpr const char* where = "TransformTree::setLocalPoses()";
    const std::size_t count = poses.size();
    for (std::size_t i = 0; i < count; ++i) {
        // Requests only: a bad index ahead is reported in its turn, and never read here.
        if (i + kSlotsAhead < count && poses[i + kSlotsAhead].node.index < nodes_.size())
            __builtin_prefetch(&nodes_[poses[i + kSlotsAhead].node.index]);
        if (i + kRecordsAhead < count && poses[i + kRecordsAhead].node.index < nodes_.size()) {
            const std::uint32_t dense = nodes_[poses[i + kRecordsAhead].node.index].dense;
            if (dense < dense_.size())
                __builtin_prefetch(&dense_[dense], 1);
        }
        const LocalPose& pose = poses[i];
        if (!contains(pose.node)) {
            const std::string at = std::string(where) + ", pose " + std::to_string(i);
            throwBadHandle(pose.node, at.c_str());
        }
        const auto node = [&] {
            return describe(pose.node.index) + " (pose " + std::to_string(i) + ")";
        };
        checks::requireFinite(where, pose.position, node);
        const glm::quat unit = checks::requireRotation(where, pose.rotation, node);
        DenseNode& record = dense_[nodes_[pose.node.index].dense];
        record.position = pose.position;
        record.rotation = unit;
        markMoved(pose.node.index);
    }
}

}  // namespace sg
