// FrameOrder's paths: what a reference into its reader's own subtree waits on below the reader's
// node, the behaviours of the groups from its target's up to that node (frame_order.hpp, "Cost").
//
// Linking each path group by group is quadratic where readers on many nodes of one deep chain
// each read far below them: their paths overlap, but no two are the same, so sharing only what
// the paths of one reader node have in common saves nothing there. A vertical path is an
// interval of one heavy path plus whole tops of others (at most log2 G of those, as every light
// edge up at least doubles the subtree). Laid out on one line, heavy path after heavy path, each
// top down, every one of those is an interval of the line. An interval that straddles the
// midpoint m of a block of a disjoint sparse table is the union of the block's "from x up to
// m - 1" and "from m up to y", two vertices that every interval straddling m shares; each block
// is built only as far to each side as its intervals reach. Each position is in one block per
// level, so the graph is O((n + G) log G) at worst, and a chain whose readers all read its bottom
// builds at most 2 G vertices, as each level's only busy block is the one at the bottom. The
// vertices stand for exactly "these behaviours are done", so every reader waits on the same
// behaviours as with an edge from each, and the order is the same.

#include <algorithm>
#include <bit>

#include "scene/frame_order.hpp"

namespace sg {

void FrameOrder::buildPaths() {
    const std::size_t groups = groupBegin_.size() - 1;
    pathRanges_.clear();
    pathLine_.clear();
    pathVertices_ = 0;
    // The forest: every group on a path with every group above it, so that a heavy path's top
    // is where a path leaves it. Each group is climbed once: a climb stops at the first group
    // already on it, whose ancestors all are.
    pathMarked_.assign(groups, false);
    bool any = false;
    for (const Reference& reference : references_) {
        if (reference.group == kNone || !reference.ownSubtree ||
            reference.group == groupOf_[reference.reader])
            continue;
        any = true;
        for (std::uint32_t g = reference.group; g != kNone && !pathMarked_[g]; g = parentGroup(g))
            pathMarked_[g] = true;
    }
    if (any) {
        // Groups come in hierarchy order, parents first: sizes back to front, then each heavy
        // path top down from its top, the first child of the largest subtree going on down.
        pathSize_.assign(groups, 1);
        pathHeavy_.assign(groups, kNone);
        pathHead_.resize(groups);
        pathPos_.resize(groups);
        for (std::uint32_t g = std::uint32_t(groups); g-- > 0;) {
            if (pathMarked_[g] && parentOf_[g] != kNone)
                pathSize_[parentOf_[g]] += pathSize_[g];
        }
        for (std::uint32_t g = 0; g < groups; ++g) {
            const std::uint32_t p = pathMarked_[g] ? parentOf_[g] : kNone;
            if (p != kNone && (pathHeavy_[p] == kNone || pathSize_[g] > pathSize_[pathHeavy_[p]]))
                pathHeavy_[p] = g;
        }
        for (std::uint32_t g = 0; g < groups; ++g) {
            if (!pathMarked_[g] || (parentOf_[g] != kNone && pathHeavy_[parentOf_[g]] == g))
                continue;
            for (std::uint32_t h = g; h != kNone; h = pathHeavy_[h]) {
                pathHead_[h] = g;
                pathPos_[h] = std::uint32_t(pathLine_.size());
                pathLine_.push_back(h);
            }
        }
    }
    const std::size_t positions = pathLine_.size();
    pathLeftFrom_.assign(positions, kNone);
    pathRightTo_.assign(positions, kNone);
    for (Reference& reference : references_) {
        reference.rangeBegin = std::uint32_t(pathRanges_.size());
        if (reference.group != kNone && reference.ownSubtree) {
            // Up heavy path by heavy path to the reader's node's, then the part of that one below
            // the node (none where the path joins it at the node, from a light child).
            const std::uint32_t own = groupOf_[reference.reader];
            std::uint32_t g = reference.group;
            for (; g != own && pathHead_[g] != pathHead_[own]; g = parentOf_[pathHead_[g]])
                addRange(pathPos_[pathHead_[g]], pathPos_[g]);
            if (g != own)
                addRange(pathPos_[own] + 1, pathPos_[g]);
        }
        reference.rangeEnd = std::uint32_t(pathRanges_.size());
    }
    pathLeftBase_.resize(positions);
    pathRightBase_.resize(positions);
    for (std::uint32_t m = 1; m < positions; ++m) {
        if (pathLeftFrom_[m] != kNone) {
            pathLeftBase_[m] = pathVertices_;
            pathVertices_ += m - pathLeftFrom_[m];
        }
        if (pathRightTo_[m] != kNone) {
            pathRightBase_[m] = pathVertices_;
            pathVertices_ += pathRightTo_[m] - m + 1;
        }
    }
}

// The block of an interval: the one whose midpoint m it straddles, first < m <= last, found by
// the highest bit where its ends differ. One position, x, is the right side of the block of
// midpoint x, or for position 0 (no block's midpoint) the left side of midpoint 1's.
namespace {
std::uint32_t midpointOf(std::uint32_t first, std::uint32_t last) {
    if (first == last)
        return first == 0 ? 1 : first;
    const int k = std::bit_width(first ^ last) - 1;
    return (last >> k) << k;
}
}  // namespace

void FrameOrder::addRange(std::uint32_t first, std::uint32_t last) {
    pathRanges_.emplace_back(first, last);
    const std::uint32_t m = midpointOf(first, last);
    if (first < m)
        pathLeftFrom_[m] = std::min(pathLeftFrom_[m], first);
    if (last >= m && (pathRightTo_[m] == kNone || pathRightTo_[m] < last))
        pathRightTo_[m] = last;
}

// The one or two vertices (second kNone: one) that together wait on exactly the interval.
std::pair<std::uint32_t, std::uint32_t> FrameOrder::rangeVertices(
    std::pair<std::uint32_t, std::uint32_t> range) const {
    const auto [first, last] = range;
    const std::uint32_t m = midpointOf(first, last);
    std::uint32_t left = kNone, right = kNone;
    if (first < m)
        left = pathVertex(pathLeftBase_[m] + (m - 1 - first));
    if (last >= m)
        right = pathVertex(pathRightBase_[m] + (last - m));
    return left == kNone ? std::pair(right, kNone) : std::pair(left, right);
}

// Each side of a block is a chain away from its midpoint: a vertex waits on its position's
// behaviours and on the vertex before it, nearer the midpoint.
void FrameOrder::addPathEdges() {
    const auto link = [&](std::uint32_t position, std::uint32_t vertex, std::uint32_t before) {
        const std::uint32_t g = pathLine_[position];
        for (std::uint32_t b = groupBegin_[g]; b < groupBegin_[g + 1]; ++b)
            edges_.emplace_back(b, vertex);
        if (before != kNone)
            edges_.emplace_back(before, vertex);
    };
    for (std::uint32_t m = 1; m < pathLine_.size(); ++m) {
        if (pathLeftFrom_[m] != kNone) {
            std::uint32_t before = kNone;
            for (std::uint32_t x = m; x-- > pathLeftFrom_[m];) {
                const std::uint32_t vertex = pathVertex(pathLeftBase_[m] + (m - 1 - x));
                link(x, vertex, before);
                before = vertex;
            }
        }
        if (pathRightTo_[m] != kNone) {
            std::uint32_t before = kNone;
            for (std::uint32_t x = m; x <= pathRightTo_[m]; ++x) {
                const std::uint32_t vertex = pathVertex(pathRightBase_[m] + (x - m));
                link(x, vertex, before);
                before = vertex;
            }
        }
    }
}

// For lateReferences(): per path vertex, the behaviour it waits on that ran last, indexed like
// the other vertices after the behaviours (vertex - n).
void FrameOrder::pathLastMovers(std::vector<std::uint32_t>& lastMover,
                                const std::vector<std::uint32_t>& position) const {
    const std::size_t n = nodes_.size();
    std::uint32_t last = kNone;
    const auto take = [&](std::uint32_t x, std::uint32_t vertex) {
        const std::uint32_t g = pathLine_[x];
        for (std::uint32_t b = groupBegin_[g]; b < groupBegin_[g + 1]; ++b) {
            if (last == kNone || position[b] > position[last])
                last = b;
        }
        lastMover[vertex - n] = last;
    };
    for (std::uint32_t m = 1; m < pathLine_.size(); ++m) {
        last = kNone;
        if (pathLeftFrom_[m] != kNone) {
            for (std::uint32_t x = m; x-- > pathLeftFrom_[m];)
                take(x, pathVertex(pathLeftBase_[m] + (m - 1 - x)));
        }
        last = kNone;
        if (pathRightTo_[m] != kNone) {
            for (std::uint32_t x = m; x <= pathRightTo_[m]; ++x)
                take(x, pathVertex(pathRightBase_[m] + (x - m)));
        }
    }
}

}  // namespace sg
