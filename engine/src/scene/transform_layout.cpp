// TransformTree: the preorder layout of the dense arrays.
//
// In preorder every subtree is one contiguous range, which is what makes update() a linear pass
// and isChildOf() a range check. Structural edits only touch the links and mark the layout stale;
// relayout() then rebuilds the order once, whatever the number of edits. Appends that land at the
// end of the preorder keep it valid without a rebuild: their ancestors are exactly the nodes on
// the path from the super-root to the last slot, whose sizes are settled lazily.

#include <algorithm>
#include <vector>

#include "scene/affine.hpp"
#include "scene/dirty_set.hpp"
#include "sg/math/quaternion.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {

// Room for one more node in every array create() appends to (grown geometrically, as push_back
// grows them) and the append path made valid, so that nothing create() does after it allocates:
// if this throws (out of memory), the tree is as it was.
void TransformTree::reserveForCreate() {
    const auto roomForOne = [](auto& array) {
        if (array.size() == array.capacity())
            array.reserve(2 * array.size() + 16);
    };
    if (freeHead_ == kNone) {
        roomForOne(nodes_);
        roomForOne(names_);
    }
    roomForOne(dense_);
    roomForOne(world_);
    roomForOne(denseId_);
    roomForOne(changed_);
    dirty_.grow(denseId_.size() + 1);
    if (!layoutStale_ && !appendPathValid_) {
        appendPath_.clear();
        for (std::uint32_t d = std::uint32_t(denseId_.size() - 1);; d = dense_[d].parent) {
            appendPath_.push_back(d);
            if (d == 0)
                break;
        }
        std::reverse(appendPath_.begin(), appendPath_.end());
        appendPathValid_ = true;
    }
    roomForOne(appendPath_);
}

// Gives a newly linked node its dense slot at the end, with identity local TRS. Allocates
// nothing after reserveForCreate().
void TransformTree::appendDenseSlot(std::uint32_t id, std::uint32_t parent) {
    const std::uint32_t dense = std::uint32_t(denseId_.size());
    const std::uint32_t parentDense = nodes_[parent].dense;

    // The new slot keeps the layout a preorder only if the parent is on the path to the last
    // slot; appendPath_ is that path (ascending dense indices). Nodes left on it have growing
    // subtrees, so their sizes are only settled by ensureLayout().
    if (!layoutStale_) {
        // Usually the parent is the last node (building a chain) or near it (siblings).
        const auto at = appendPath_.back() == parentDense
                            ? appendPath_.end() - 1
                            : std::lower_bound(appendPath_.begin(), appendPath_.end(), parentDense);
        if (at != appendPath_.end() && *at == parentDense) {
            for (auto closed = at + 1; closed != appendPath_.end(); ++closed) {
                dense_[*closed].size = dense - *closed;
            }
            appendPath_.erase(at + 1, appendPath_.end());
            appendPath_.push_back(dense);
            pendingSizes_ = true;
        } else {
            layoutStale_ = true;
        }
    }

    // A new node counts as moved: its world matrix is computed by the next update() (or by a
    // query before it), like that of any other node whose local values were just set.
    dense_.push_back(
        {glm::vec3(0.0f), parentDense, glm::vec3(1.0f), 1, quatXYZW(0.0f, 0.0f, 0.0f, 1.0f)});
    world_.push_back(affine::identity());
    denseId_.push_back(id);
    changed_.push_back(true);
    dirty_.grow(denseId_.size());
    dirty_.insert(dense);
    nodes_[id].dense = dense;
}

void TransformTree::ensureLayout() {
    if (layoutStale_) {
        relayout();
    } else if (pendingSizes_) {
        const std::uint32_t end = std::uint32_t(denseId_.size());
        for (const std::uint32_t d : appendPath_)
            dense_[d].size = end - d;
        pendingSizes_ = false;
    }
}

// One preorder walk over the links (no stack: climbing uses the parent links) numbers the live
// nodes, then every dense array is permuted into that order in place, following the cycles of
// the permutation. In place because fresh arrays would cost more than the walk: first-touch page
// faults are slow, on virtual machines especially. World matrices and dirty marks travel with
// their nodes; the holes of destroyed subtrees end up past the live nodes and are cut off.
//
// Everything it allocates is allocated before the first change, so that if that throws (out of
// memory) the tree is as it was. (Only the debug checker at the end allocates after, when the new
// layout is complete.)
void TransformTree::relayout() {
    const std::uint32_t oldSize = std::uint32_t(denseId_.size());
    const std::uint32_t count = std::uint32_t(liveCount_ + 1);
    std::vector<std::uint32_t> from;  // new dense index -> old dense index
    from.reserve(oldSize);
    std::vector<bool> seen(oldSize, false), placed(oldSize, false);
    DirtySet dirty;
    dirty.grow(count);

    std::uint32_t id = kRootId;
    for (bool done = false; !done;) {
        Node& node = nodes_[id];
        from.push_back(node.dense);
        node.dense = std::uint32_t(from.size() - 1);
        if (node.firstChild != kNone) {
            id = node.firstChild;
            continue;
        }
        // After a leaf comes the next sibling of the nearest node (it or an ancestor) that has one.
        for (;;) {
            const Node& leaving = nodes_[id];
            if (id == kRootId) {
                done = true;
                break;
            }
            if (leaving.nextSibling != kNone) {
                id = leaving.nextSibling;
                break;
            }
            id = leaving.parent;
        }
    }

    // Holes take the places after the live nodes, making `from` a permutation of [0, oldSize).
    for (const std::uint32_t old : from)
        seen[old] = true;
    for (std::uint32_t old = 0; old < oldSize; ++old) {
        if (!seen[old])
            from.push_back(old);
    }
    for (std::uint32_t d = 0; d < count; ++d) {
        if (dirty_.contains(from[d]))
            dirty.insert(d);
    }

    // slot[j] = slot[from[j]] for every j, one cycle at a time.
    for (std::uint32_t start = 0; start < oldSize; ++start) {
        if (placed[start])
            continue;
        const DenseNode local = dense_[start];
        const affine::Affine world = world_[start];
        const std::uint32_t denseId = denseId_[start];
        const bool changed = changed_[start];
        std::uint32_t j = start;
        for (;;) {
            placed[j] = true;
            const std::uint32_t source = from[j];
            if (source == start)
                break;
            dense_[j] = dense_[source];
            world_[j] = world_[source];
            denseId_[j] = denseId_[source];
            changed_[j] = changed_[source];
            j = source;
        }
        dense_[j] = local;
        world_[j] = world;
        denseId_[j] = denseId;
        changed_[j] = changed;
    }

    dense_.resize(count);
    world_.resize(count);
    denseId_.resize(count);
    changed_.resize(count);
    dense_[0].parent = 0;
    dense_[0].size = 1;
    for (std::uint32_t d = 1; d < count; ++d) {
        dense_[d].parent = nodes_[nodes_[denseId_[d]].parent].dense;
        dense_[d].size = 1;
    }
    // Subtree sizes, children first: a parent always comes before its children.
    for (std::uint32_t d = count - 1; d > 0; --d)
        dense_[dense_[d].parent].size += dense_[d].size;
    dirty_ = std::move(dirty);

    layoutStale_ = false;
    pendingSizes_ = false;
    appendPathValid_ = false;
    appendPath_.clear();
    holes_ = 0;
    ++layoutChanges_;  // every node may have a new dense index
    checkLayout();
}

}  // namespace sg
