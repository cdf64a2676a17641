// TransformTree: the debug-only checker. Builds without NDEBUG (the asan preset) re-check the tree
// after every change, so that a broken link is caught at the edit that broke it rather than in
// some later update: the links around each node a link edit touched (O(1) each), and every array
// against the links after each relayout (O(N), as the relayout itself is). A broken invariant is a
// bug in this class, not in the caller's use of it: it aborts, saying what broke and where.

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "scene/dirty_set.hpp"
#include "sg/scene/transform_tree.hpp"

#ifndef NDEBUG

namespace sg {
namespace {

void require(bool holds, const char* what, std::uint32_t id) {
    if (holds)
        return;
    std::fprintf(stderr, "TransformTree: broken invariant at slot %u: %s\n", id, what);
    std::abort();
}

}  // namespace

// id is linked: its neighbours point back at it, and its parent's list begins or ends at it where
// it has no neighbour.
void TransformTree::checkLinks(std::uint32_t id) const {
    require(id < nodes_.size(), "a slot past the end", id);
    const Node& node = nodes_[id];
    require(node.parent < nodes_.size(), "a parent past the end", id);
    const Node& parent = nodes_[node.parent];
    require(parent.childCount > 0, "a parent with no children", id);
    if (node.prevSibling == kNone) {
        require(parent.firstChild == id, "no previous sibling, yet not its parent's first child",
                id);
    } else {
        require(nodes_[node.prevSibling].nextSibling == id &&
                    nodes_[node.prevSibling].parent == node.parent,
                "its previous sibling does not lead back to it", id);
    }
    if (node.nextSibling == kNone) {
        require(parent.lastChild == id, "no next sibling, yet not its parent's last child", id);
    } else {
        require(nodes_[node.nextSibling].prevSibling == id &&
                    nodes_[node.nextSibling].parent == node.parent,
                "its next sibling does not lead back to it", id);
    }
}

// After unlinking a node from `parent`: the list it left still holds together around `prev` and
// `next`, its old neighbours (kNone at an end).
void TransformTree::checkUnlinked(std::uint32_t parent, std::uint32_t prev,
                                  std::uint32_t next) const {
    if (prev != kNone)
        checkLinks(prev);
    if (next != kNone)
        checkLinks(next);
    const Node& p = nodes_[parent];
    require((p.childCount == 0) == (p.firstChild == kNone) &&
                (p.firstChild == kNone) == (p.lastChild == kNone),
            "child count, first and last child disagree", parent);
}

// Every live node once, in the preorder of the links, at its dense index; each array as long as
// the others; parents, child counts and subtree sizes as the links say.
void TransformTree::checkLayout() const {
    const std::size_t slots = denseId_.size();
    require(dense_.size() == slots && world_.size() == slots && changed_.size() == slots &&
                dirty_.words() * 64 >= slots,
            "the dense arrays differ in length", kRootId);
    require(slots == liveCount_ + 1 && holes_ == 0, "holes or lost nodes after a relayout",
            kRootId);
    std::uint32_t d = 0;
    std::uint32_t id = kRootId;
    for (bool done = false; !done;) {
        const Node& node = nodes_[id];
        require(node.dense == d && denseId_[d] == id, "not at its place in the preorder", id);
        require(id == kRootId || dense_[d].parent == nodes_[node.parent].dense,
                "its dense parent is not its parent", id);
        std::uint32_t children = 0;
        for (std::uint32_t c = node.firstChild; c != kNone; c = nodes_[c].nextSibling) {
            require(nodes_[c].parent == id, "a child that names another parent", c);
            ++children;
        }
        require(children == node.childCount, "its child count is not its number of children", id);
        ++d;
        if (node.firstChild != kNone) {
            id = node.firstChild;
            continue;
        }
        for (;;) {
            if (id == kRootId) {
                done = true;
                break;
            }
            if (nodes_[id].nextSibling != kNone) {
                id = nodes_[id].nextSibling;
                break;
            }
            id = nodes_[id].parent;
        }
    }
    require(d == slots, "the walk and the arrays disagree on the count", kRootId);
    std::vector<std::uint32_t> sizes(slots, 1);
    for (std::uint32_t n = std::uint32_t(slots) - 1; n > 0; --n)
        sizes[dense_[n].parent] += sizes[n];
    for (std::uint32_t n = 0; n < slots; ++n)
        require(dense_[n].size == sizes[n], "its subtree size is wrong", denseId_[n]);
}

}  // namespace sg

#endif  // NDEBUG
