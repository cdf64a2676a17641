// FrameOrder: hierarchy order, with each behaviour that reads a node moved after what moves it.

#include "scene/frame_order.hpp"

#include <algorithm>
#include <functional>

#include "sg/scene/transform_tree.hpp"

namespace sg {

void FrameOrder::clear() {
    nodes_.clear();
    references_.clear();
    order_.clear();
    brokeCycle_ = false;
}

void FrameOrder::addBehaviour(TransformHandle node) {
    nodes_.push_back(node);
}

void FrameOrder::addReference(const Transform& target) {
    references_.push_back({std::uint32_t(nodes_.size() - 1), target});
}

// The nearest node at or above `node` that has behaviours, as its group. Every node the walk
// passes remembers the answer for the rest of this compute(), so however many references point
// into a deep chain, each node of it is climbed once.
std::uint32_t FrameOrder::groupOfNode(const Transform& node) {
    climb_.clear();
    std::uint32_t found = kNone;
    for (Transform x = node; x; x = x.parent()) {
        const std::uint32_t slot = x.handle().index;
        if (slot < slotStamp_.size() && slotStamp_[slot] == stamp_) {
            found = slotGroup_[slot];
            break;
        }
        climb_.push_back(slot);
    }
    for (const std::uint32_t slot : climb_) {
        if (slot >= slotStamp_.size()) {
            slotStamp_.resize(std::size_t(slot) + 1, 0);
            slotGroup_.resize(std::size_t(slot) + 1, kNone);
        }
        slotStamp_[slot] = stamp_;
        slotGroup_[slot] = found;
    }
    return found;
}

std::uint32_t FrameOrder::parentGroup(std::uint32_t group) {
    if (!parentKnown_[group]) {
        const Transform parent = Transform(*tree_, nodes_[groupBegin_[group]]).parent();
        parentOf_[group] = parent ? groupOfNode(parent) : kNone;
        parentKnown_[group] = true;
    }
    return parentOf_[group];
}

// Hierarchy order puts the behaviours of the target's ancestors before those of the target, so
// the last behaviour that moves it is the last of its nearest group: the reader must come after
// that. A target in the reader's own subtree is moved by the reader's later siblings on its node
// and by everything below, all of which hierarchy order runs after the reader.
bool FrameOrder::satisfiedInHierarchyOrder(const Reference& reference) const {
    const std::uint32_t end = groupBegin_[reference.group + 1];
    if (!reference.ownSubtree)
        return end <= reference.reader;
    return reference.group == groupOf_[reference.reader] && reference.reader + 1 == end;
}

void FrameOrder::compute(TransformTree& tree) {
    tree_ = &tree;
    order_.clear();
    graphSize_ = 0;
    brokeCycle_ = false;
    cycleMode_ = false;
    const std::size_t n = nodes_.size();
    groupBegin_.clear();
    groupOf_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        if (i == 0 || nodes_[i] != nodes_[i - 1])
            groupBegin_.push_back(std::uint32_t(i));
        groupOf_[i] = std::uint32_t(groupBegin_.size() - 1);
    }
    const std::size_t groups = groupBegin_.size();
    groupBegin_.push_back(std::uint32_t(n));
    parentKnown_.assign(groups, false);
    parentOf_.resize(groups);

    if (++stamp_ == 0) {  // wrapped: the old stamps could match again
        std::fill(slotStamp_.begin(), slotStamp_.end(), 0);
        stamp_ = 1;
    }
    for (std::uint32_t g = 0; g < groups; ++g) {
        const std::uint32_t slot = nodes_[groupBegin_[g]].index;
        if (slot >= slotStamp_.size()) {
            slotStamp_.resize(std::size_t(slot) + 1, 0);
            slotGroup_.resize(std::size_t(slot) + 1, kNone);
        }
        slotStamp_[slot] = stamp_;
        slotGroup_[slot] = g;
    }

    bool needSort = false;
    for (Reference& reference : references_) {
        reference.group = kNone;
        reference.ownSubtree = false;
        const Transform& target = reference.target;
        if (!target || target.tree() != &tree || !target.alive())
            continue;
        reference.group = groupOfNode(target);
        if (reference.group == kNone)
            continue;  // nothing moves it
        reference.ownSubtree = target.isChildOf(Transform(tree, nodes_[reference.reader]));
        if (!satisfiedInHierarchyOrder(reference))
            needSort = true;
    }
    if (!needSort)
        return;
    buildGraph();
    sort();
}

// The vertices a reference's reader waits on. Outside the reader's subtree: the target's group
// vertex. Inside it, the reader itself is one of the movers, and its own edge is left out: it
// waits on the behaviours of the groups from the target's up to its own node's, its node's other
// behaviours, and the group vertex above its node. Those other behaviours are the two chain
// vertices around the reader, not an edge each: k behaviours on a node that all read it would
// otherwise be k * k edges (10000 of them took 6 s and 1.2 GB a frame). And the groups up to its
// node are a few path vertices (frame_order_paths.cpp), not an edge per behaviour: 1000 readers
// on the top of a 1000-deep chain, reading its bottom, were otherwise 10^6 edges (7 ms a frame),
// 10000 on a 10000-deep one 10^8 (2.2 s and 1.2 GB).
template <typename Visit>
void FrameOrder::forEachPredecessor(const Reference& reference, Visit&& visit) {
    const std::size_t n = nodes_.size();
    if (!reference.ownSubtree) {
        visit(std::uint32_t(n + doneIndex_[reference.group]));
        return;
    }
    const std::uint32_t own = groupOf_[reference.reader];
    for (std::uint32_t i = reference.rangeBegin; i < reference.rangeEnd; ++i) {
        const auto [first, second] = rangeVertices(pathRanges_[i]);
        visit(first);
        if (second != kNone)
            visit(second);
    }
    const std::uint32_t j = reference.reader - groupBegin_[own];
    if (j > 0)
        visit(chainVertex(own, j, false));
    if (reference.reader + 1 < groupBegin_[own + 1])
        visit(chainVertex(own, j + 1, true));
    const std::uint32_t above = parentGroup(own);
    if (above != kNone)
        visit(std::uint32_t(n + doneIndex_[above]));
}

void FrameOrder::buildGraph() {
    const std::size_t n = nodes_.size();
    const std::size_t groups = groupBegin_.size() - 1;
    // The group vertices some reference waits on, with every group above them (a group's vertex
    // waits on its parent group's).
    constexpr std::uint32_t kWanted = kNone - 1;
    doneIndex_.assign(groups, kNone);
    for (const Reference& reference : references_) {
        if (reference.group == kNone)
            continue;
        std::uint32_t g =
            reference.ownSubtree ? parentGroup(groupOf_[reference.reader]) : reference.group;
        for (; g != kNone && doneIndex_[g] == kNone; g = parentGroup(g))
            doneIndex_[g] = kWanted;
    }
    doneGroup_.clear();
    for (std::uint32_t g = 0; g < groups; ++g) {
        if (doneIndex_[g] == kWanted) {
            doneIndex_[g] = std::uint32_t(doneGroup_.size());
            doneGroup_.push_back(g);
        }
    }

    // Chain vertices, for the nodes of readers that read their own subtree: prefix j is "the
    // node's first j behaviours are done", suffix j "its behaviours from the j-th on are".
    chainBase_.assign(groups, kNone);
    chainVertices_ = 0;
    for (const Reference& reference : references_) {
        if (reference.group == kNone || !reference.ownSubtree)
            continue;
        const std::uint32_t own = groupOf_[reference.reader];
        const std::uint32_t k = groupBegin_[own + 1] - groupBegin_[own];
        if (k > 1 && chainBase_[own] == kNone) {
            chainBase_[own] = chainVertices_;
            chainVertices_ += 2 * (k - 1);
        }
    }

    buildPaths();

    edges_.clear();
    for (std::uint32_t g = 0; g < groups; ++g) {
        if (chainBase_[g] == kNone)
            continue;
        const std::uint32_t first = groupBegin_[g];
        const std::uint32_t k = groupBegin_[g + 1] - first;
        for (std::uint32_t j = 1; j < k; ++j) {
            edges_.emplace_back(first + j - 1, chainVertex(g, j, false));
            if (j > 1)
                edges_.emplace_back(chainVertex(g, j - 1, false), chainVertex(g, j, false));
        }
        for (std::uint32_t j = k - 1; j >= 1; --j) {
            edges_.emplace_back(first + j, chainVertex(g, j, true));
            if (j + 1 < k)
                edges_.emplace_back(chainVertex(g, j + 1, true), chainVertex(g, j, true));
        }
    }
    for (const std::uint32_t g : doneGroup_) {
        const std::uint32_t parent = parentGroup(g);
        if (parent != kNone)
            edges_.emplace_back(std::uint32_t(n + doneIndex_[parent]),
                                std::uint32_t(n + doneIndex_[g]));
    }
    addPathEdges();
    for (const Reference& reference : references_) {
        if (reference.group == kNone)
            continue;
        forEachPredecessor(
            reference, [&](std::uint32_t from) { edges_.emplace_back(from, reference.reader); });
    }

    const std::size_t vertices = n + doneGroup_.size() + chainVertices_ + pathVertices_;
    // Counting sort by source: edgeBegin_[v] counts up to the end of v's edges, then each edge,
    // taken back to front, moves its source's mark down to the slot it fills. So each vertex's
    // successors keep the order they were listed in, and edgeBegin_[v] ends at v's first.
    edgeBegin_.assign(vertices + 1, 0);
    waiting_.assign(vertices, 0);
    for (const auto& [from, to] : edges_) {
        ++edgeBegin_[from];
        ++waiting_[to];
    }
    for (std::size_t v = 1; v <= vertices; ++v)
        edgeBegin_[v] += edgeBegin_[v - 1];
    edgeTarget_.resize(edges_.size());
    for (auto e = edges_.rbegin(); e != edges_.rend(); ++e)
        edgeTarget_[--edgeBegin_[e->first]] = e->second;
    std::size_t toGroups = 0;
    for (std::size_t b = 0; b < n; ++b) {
        const std::uint32_t done = doneIndex_[groupOf_[b]];
        if (done != kNone) {
            ++waiting_[n + done];
            ++toGroups;
        }
    }
    graphSize_ = vertices + edges_.size() + toGroups;
}

std::uint32_t FrameOrder::chainVertex(std::uint32_t group, std::uint32_t j, bool suffix) const {
    const std::uint32_t k = groupBegin_[group + 1] - groupBegin_[group];
    return std::uint32_t(nodes_.size() + doneGroup_.size() + chainBase_[group] +
                         (suffix ? k - 1 : 0) + j - 1);
}

std::uint32_t FrameOrder::pathVertex(std::uint32_t path) const {
    return std::uint32_t(nodes_.size() + doneGroup_.size() + chainVertices_ + path);
}

std::uint32_t FrameOrder::successorCount(std::uint32_t vertex) const {
    const std::uint32_t listed = edgeBegin_[vertex + 1] - edgeBegin_[vertex];
    const bool toGroup = vertex < nodes_.size() && doneIndex_[groupOf_[vertex]] != kNone;
    return listed + (toGroup ? 1 : 0);
}

std::uint32_t FrameOrder::successor(std::uint32_t vertex, std::uint32_t i) const {
    const std::uint32_t listed = edgeBegin_[vertex + 1] - edgeBegin_[vertex];
    if (i < listed)
        return edgeTarget_[edgeBegin_[vertex] + i];
    return std::uint32_t(nodes_.size() + doneIndex_[groupOf_[vertex]]);
}

// Kahn's algorithm. The behaviours that are ready from the start are taken by a cursor that
// moves through hierarchy order once; those that become ready later go through a heap; the next
// to run is the first, in hierarchy order, of both. A group vertex is done as soon as all it
// waits on is.
void FrameOrder::sort() {
    const std::size_t n = nodes_.size();
    isDone_.assign(waiting_.size(), false);
    ready_.clear();
    order_.reserve(n);
    std::size_t cursor = 0;
    while (order_.size() < n) {
        while (cursor < n && (isDone_[cursor] || waiting_[cursor] != 0))
            ++cursor;
        while (!ready_.empty() && isDone_[ready_.front()]) {
            std::pop_heap(ready_.begin(), ready_.end(), std::greater<>());
            ready_.pop_back();
        }
        std::uint32_t next = cursor < n ? std::uint32_t(cursor) : kNone;
        if (!ready_.empty() && ready_.front() < next) {
            next = ready_.front();
            std::pop_heap(ready_.begin(), ready_.end(), std::greater<>());
            ready_.pop_back();
        }
        if (next == kNone) {
            // Everything left waits on something else left: a cycle. The first behaviour that
            // waits only on its own cycle runs, as if it did not wait at all.
            if (!cycleMode_)
                startCycleMode();
            brokeCycle_ = true;
            while (!candidates_.empty() && isDone_[candidates_.front()]) {
                std::pop_heap(candidates_.begin(), candidates_.end(), std::greater<>());
                candidates_.pop_back();
            }
            if (!candidates_.empty()) {
                next = candidates_.front();
                std::pop_heap(candidates_.begin(), candidates_.end(), std::greater<>());
                candidates_.pop_back();
            } else {  // cannot happen (a stuck graph has a cycle that waits on nothing else)
                next = 0;
                while (isDone_[next])
                    ++next;
            }
        }
        done(next);
    }
}

void FrameOrder::done(std::uint32_t vertex) {
    const std::size_t n = nodes_.size();
    isDone_[vertex] = true;
    order_.push_back(vertex);
    firing_.clear();
    firing_.push_back(vertex);
    while (!firing_.empty()) {
        const std::uint32_t u = firing_.back();
        firing_.pop_back();
        const std::uint32_t count = successorCount(u);
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint32_t w = successor(u, i);
            if (cycleMode_ && component_[u] != component_[w] && --outside_[component_[w]] == 0)
                addCandidates(component_[w]);
            if (--waiting_[w] != 0 || isDone_[w])
                continue;
            if (w < n) {
                ready_.push_back(w);
                std::push_heap(ready_.begin(), ready_.end(), std::greater<>());
            } else {
                isDone_[w] = true;
                firing_.push_back(w);
            }
        }
    }
}

// Counts, for each cycle (strongly connected component), what its vertices wait on outside it.
// A cycle that waits on nothing outside is one to break, at any of its behaviours: running one
// early breaks only references inside that cycle. Counted per behaviour instead, a behaviour that
// waits inside its cycle on a group vertex would pass, though that vertex still waits on an
// ancestor's mover outside (on another cycle, say): it would read its target before that mover.
void FrameOrder::startCycleMode() {
    const std::uint32_t components = findCycles();
    const std::size_t n = nodes_.size();
    outside_.assign(components, 0);
    for (std::uint32_t u = 0; u < waiting_.size(); ++u) {
        if (isDone_[u])
            continue;
        const std::uint32_t count = successorCount(u);
        for (std::uint32_t i = 0; i < count; ++i) {
            const std::uint32_t w = successor(u, i);
            if (component_[u] != component_[w])
                ++outside_[component_[w]];
        }
    }
    // Each component's behaviours, ascending, by a counting sort.
    componentBegin_.assign(std::size_t(components) + 1, 0);
    for (std::uint32_t b = 0; b < n; ++b)
        ++componentBegin_[component_[b] + 1];
    for (std::uint32_t c = 0; c < components; ++c)
        componentBegin_[c + 1] += componentBegin_[c];
    componentMembers_.resize(n);
    fill_ = componentBegin_;
    for (std::uint32_t b = 0; b < n; ++b)
        componentMembers_[fill_[component_[b]]++] = b;
    candidates_.clear();
    for (std::uint32_t b = 0; b < n; ++b) {
        if (!isDone_[b] && outside_[component_[b]] == 0)
            candidates_.push_back(b);  // ascending: already a min-heap
    }
    cycleMode_ = true;
}

void FrameOrder::addCandidates(std::uint32_t component) {
    for (std::uint32_t k = componentBegin_[component]; k < componentBegin_[component + 1]; ++k) {
        const std::uint32_t b = componentMembers_[k];
        if (!isDone_[b]) {
            candidates_.push_back(b);
            std::push_heap(candidates_.begin(), candidates_.end(), std::greater<>());
        }
    }
}

// Tarjan's strongly connected components, with an explicit stack. A vertex that has an index but
// no component yet is on Tarjan's stack. Returns the number of components.
std::uint32_t FrameOrder::findCycles() {
    const std::uint32_t vertices = std::uint32_t(waiting_.size());
    component_.assign(vertices, kNone);
    tarjanIndex_.assign(vertices, kNone);
    tarjanLow_.assign(vertices, 0);
    tarjanStack_.clear();
    calls_.clear();
    std::uint32_t counter = 0;
    std::uint32_t components = 0;
    const auto visit = [&](std::uint32_t v) {
        tarjanIndex_[v] = tarjanLow_[v] = counter++;
        tarjanStack_.push_back(v);
        calls_.emplace_back(v, 0);
    };
    for (std::uint32_t start = 0; start < vertices; ++start) {
        if (tarjanIndex_[start] != kNone)
            continue;
        visit(start);
        while (!calls_.empty()) {
            const std::uint32_t v = calls_.back().first;
            const std::uint32_t i = calls_.back().second;
            if (i < successorCount(v)) {
                ++calls_.back().second;
                const std::uint32_t w = successor(v, i);
                if (tarjanIndex_[w] == kNone)
                    visit(w);
                else if (component_[w] == kNone)
                    tarjanLow_[v] = std::min(tarjanLow_[v], tarjanIndex_[w]);
                continue;
            }
            if (tarjanLow_[v] == tarjanIndex_[v]) {
                std::uint32_t w;
                do {
                    w = tarjanStack_.back();
                    tarjanStack_.pop_back();
                    component_[w] = components;
                } while (w != v);
                ++components;
            }
            calls_.pop_back();
            if (!calls_.empty()) {
                const std::uint32_t parent = calls_.back().first;
                tarjanLow_[parent] = std::min(tarjanLow_[parent], tarjanLow_[v]);
            }
        }
    }
    return components;
}

std::vector<FrameOrder::Late> FrameOrder::lateReferences() {
    std::vector<Late> late;
    if (!brokeCycle_)
        return late;
    const std::size_t n = nodes_.size();
    std::vector<std::uint32_t> position(n);
    for (std::uint32_t k = 0; k < n; ++k)
        position[order_[k]] = k;
    // For each group vertex, the behaviour it waits on that runs last. Groups come in hierarchy
    // order, so a group's parent group is done before it.
    std::vector<std::uint32_t> lastMover(doneGroup_.size() + chainVertices_ + pathVertices_);
    for (std::uint32_t d = 0; d < doneGroup_.size(); ++d) {
        const std::uint32_t g = doneGroup_[d];
        std::uint32_t last = groupBegin_[g];
        for (std::uint32_t b = groupBegin_[g]; b < groupBegin_[g + 1]; ++b) {
            if (position[b] > position[last])
                last = b;
        }
        const std::uint32_t parent = parentGroup(g);
        if (parent != kNone && position[lastMover[doneIndex_[parent]]] > position[last])
            last = lastMover[doneIndex_[parent]];
        lastMover[d] = last;
    }
    const auto later = [&](std::uint32_t a, std::uint32_t b) {
        return position[a] > position[b] ? a : b;
    };
    for (std::uint32_t g = 0; g + 1 < groupBegin_.size(); ++g) {
        if (chainBase_[g] == kNone)
            continue;
        const std::uint32_t first = groupBegin_[g];
        const std::uint32_t k = groupBegin_[g + 1] - first;
        for (std::uint32_t j = 1, last = first; j < k; ++j) {
            last = later(last, first + j - 1);
            lastMover[chainVertex(g, j, false) - n] = last;
        }
        for (std::uint32_t j = k - 1, last = first + k - 1; j >= 1; --j) {
            last = later(last, first + j);
            lastMover[chainVertex(g, j, true) - n] = last;
        }
    }
    pathLastMovers(lastMover, position);
    std::uint32_t ordinal = 0;
    for (std::size_t r = 0; r < references_.size(); ++r) {
        const Reference& reference = references_[r];
        ordinal = r > 0 && references_[r - 1].reader == reference.reader ? ordinal + 1 : 0;
        if (reference.group == kNone)
            continue;
        std::uint32_t mover = kNone;
        forEachPredecessor(reference, [&](std::uint32_t from) {
            const std::uint32_t b = from < n ? from : lastMover[from - n];
            if (mover == kNone || position[b] > position[mover])
                mover = b;
        });
        if (mover != kNone && position[mover] > position[reference.reader])
            late.push_back({reference.reader, ordinal, mover});
    }
    return late;
}

}  // namespace sg
