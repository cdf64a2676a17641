// Private: the order in which a Scene runs its behaviours in a frame, so that a behaviour that
// reads a node through a NodeReference reads it after everything that moves it this frame.
//
// The rule. Start from hierarchy order (parents before children, siblings in order, a node's
// behaviours in the order added). A behaviour R that references a node X must run after every
// behaviour B != R attached to X or to an ancestor of X: those are the ones that move X's world
// position. The order is the stable topological order of those constraints closest to hierarchy
// order: Kahn's algorithm, always taking the ready behaviour that comes first in hierarchy order.
// So a scene whose references all point backwards (what R follows comes before R) keeps
// hierarchy order exactly, and such a scene costs no sort at all.
//
// Cycles (A follows B while B follows A, directly or through ancestors) cannot all be satisfied.
// When no behaviour is ready, the first in hierarchy order among those that only wait on their
// own cycle (nothing outside the cycle holds them back) runs next, and the sort goes on. Only
// references inside a cycle ever go unsatisfied, and the same scene always gives the same order.
//
// Cost, for n behaviours, G nodes that have behaviours and r references: O(n + G + r) when
// hierarchy order already satisfies every reference, plus the walks up from each referenced node
// to its nearest ancestor with behaviours (each node walked at most once per compute()). Sorting
// adds O((n + r) log n). A reference into the reader's own subtree waits on the behaviours of
// the nodes from its target up to the reader's node, its path: a vertical path of the tree of
// nodes with behaviours. Readers on many nodes of one deep chain, each reading far below, have
// paths that overlap but are never the same, so linking each path node by node was quadratic
// there (before: a reader of the bottom on each node of a 10,000-deep chain, 10^8 edges). The
// nodes on paths are laid out instead on a line of heavy paths, where a path is O(log G)
// intervals, each waited on through two vertices of a disjoint sparse table that is built only
// as far as some interval needs it (frame_order_paths.cpp): O((n + G + r) log G) at worst (paths
// of every length all over a deep chain), O(n + G + r) where a chain's readers all read its
// bottom or read as far below as one another. A cycle adds one O(graph) pass to find the cycles.
// Nothing recurses (a million-deep chain is fine), and the buffers are kept from one compute() to
// the next, so a frame allocates only when it outgrows them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "sg/scene/transform.hpp"
#include "sg/scene/transform_handle.hpp"

namespace sg {

class TransformTree;

class FrameOrder {
  public:
    // A reference the order leaves unsatisfied (a cycle's): behaviour `reader` reads the target of
    // its `referenceOfReader`-th reference before behaviour `mover`, which moves it, has run.
    // Indices are positions in hierarchy order, as given to addBehaviour().
    struct Late {
        std::uint32_t reader = 0;
        std::uint32_t referenceOfReader = 0;
        std::uint32_t mover = 0;
    };

    // The input, given anew for each compute(): the behaviours in hierarchy order (a node's
    // behaviours one after the other), each followed by the targets of its references.
    void clear();
    void addBehaviour(TransformHandle node);
    // A target of the behaviour added last. A null target, a destroyed one or one of another
    // tree constrains nothing.
    void addReference(const Transform& target);
    std::size_t behaviourCount() const { return nodes_.size(); }

    // Orders the behaviours given. The tree's layout must be current (as hierarchyOrder() leaves
    // it), so that ancestry checks are O(1).
    void compute(TransformTree& tree);
    // Positions in hierarchy order of the behaviours in the order to run them; empty when that is
    // hierarchy order itself.
    std::span<const std::uint32_t> order() const { return order_; }
    // The vertices and edges of the graph the last compute() sorted (0: it did not sort), which
    // the cost tests bound (tests/behaviours/frame_order_cost_test.cpp).
    std::size_t graphSize() const { return graphSize_; }
    // The references the last compute() could not satisfy: none unless it broke a cycle. By
    // reader, then reference, in hierarchy order.
    std::vector<Late> lateReferences();

  private:
    static constexpr std::uint32_t kNone = 0xffffffffu;

    struct Reference {
        std::uint32_t reader;
        Transform target;
        std::uint32_t group = kNone;  // nearest node at or above the target with behaviours
        bool ownSubtree = false;      // the target is the reader's node or below it
        // Own subtree: its path is the line intervals pathRanges_[rangeBegin, rangeEnd).
        std::uint32_t rangeBegin = 0, rangeEnd = 0;
    };

    std::uint32_t groupOfNode(const Transform& node);
    std::uint32_t parentGroup(std::uint32_t group);
    bool satisfiedInHierarchyOrder(const Reference& reference) const;
    void buildGraph();
    template <typename Visit>
    void forEachPredecessor(const Reference& reference, Visit&& visit);
    void sort();
    void done(std::uint32_t vertex);
    void startCycleMode();
    void addCandidates(std::uint32_t component);
    std::uint32_t findCycles();
    std::uint32_t chainVertex(std::uint32_t group, std::uint32_t j, bool suffix) const;
    std::uint32_t pathVertex(std::uint32_t path) const;
    void buildPaths();
    void addRange(std::uint32_t first, std::uint32_t last);
    std::pair<std::uint32_t, std::uint32_t> rangeVertices(
        std::pair<std::uint32_t, std::uint32_t> range) const;
    void addPathEdges();
    void pathLastMovers(std::vector<std::uint32_t>& lastMover,
                        const std::vector<std::uint32_t>& position) const;
    std::uint32_t successorCount(std::uint32_t vertex) const;
    std::uint32_t successor(std::uint32_t vertex, std::uint32_t i) const;

    // Input.
    std::vector<TransformHandle> nodes_;
    std::vector<Reference> references_;
    TransformTree* tree_ = nullptr;

    // Groups: the nodes that have behaviours, in hierarchy order; group g holds behaviours
    // [groupBegin_[g], groupBegin_[g + 1]).
    std::vector<std::uint32_t> groupBegin_;
    std::vector<std::uint32_t> groupOf_;    // per behaviour
    std::vector<std::uint32_t> parentOf_;   // per group: the parent group, kNone: not yet known
    std::vector<bool> parentKnown_;         // per group
    std::vector<std::uint32_t> slotGroup_;  // per tree slot: nearest group at or above it
    std::vector<std::uint32_t> slotStamp_;  // per tree slot: the compute() slotGroup_ is for
    std::vector<std::uint32_t> climb_;      // groupOfNode()'s walk
    std::uint32_t stamp_ = 0;

    // The graph, for a sort. Vertices: the behaviours 0..n-1, then one per group that some
    // reference waits on ("everything at and above this node has run"), n + doneIndex_[g].
    // Each behaviour has an edge to its group's vertex, if that has one; the other edges are
    // listed by source in edgeBegin_/edgeTarget_.
    std::vector<std::uint32_t> doneIndex_;  // per group, kNone: no vertex
    std::vector<std::uint32_t> doneGroup_;  // per group vertex
    // Then, per group whose node has a reader of its own subtree and k > 1 behaviours, 2 (k - 1)
    // chain vertices from n + doneGroup_.size() + chainBase_[g]: prefixes 1..k-1, suffixes 1..k-1.
    std::vector<std::uint32_t> chainBase_;  // per group, kNone: none
    std::uint32_t chainVertices_ = 0;
    // Then the path vertices (frame_order_paths.cpp), from n + doneGroup_.size() + chainVertices_.
    // The groups on some path, with all the groups above them, make a forest, laid out on a line
    // of heavy paths, each top down: pathLine_[x] is the group at position x, pathPos_[g] the
    // position of group g, pathHead_[g] the top of its heavy path (pathSize_ and pathHeavy_, its
    // subtree's size and its heavy child, help lay it out). The line's intervals come from a
    // disjoint sparse table: the block of size 2^(k+1) with midpoint m (k: m's lowest set bit) has
    // the vertices "positions x..m-1 are done", x from m - 1 down to pathLeftFrom_[m], numbered
    // from pathLeftBase_[m], and "positions m..x are done", x from m up to pathRightTo_[m],
    // numbered from pathRightBase_[m] (kNone: no such vertices).
    std::vector<bool> pathMarked_;  // per group: on the forest
    std::vector<std::uint32_t> pathSize_, pathHeavy_, pathHead_, pathPos_;  // per group
    std::vector<std::uint32_t> pathLine_;                                   // per position
    std::vector<std::uint32_t> pathLeftFrom_, pathRightTo_;                 // per midpoint
    std::vector<std::uint32_t> pathLeftBase_, pathRightBase_;               // per midpoint
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pathRanges_;       // first, last
    std::uint32_t pathVertices_ = 0;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_;
    std::vector<std::uint32_t> edgeBegin_, edgeTarget_;
    std::vector<std::uint32_t> waiting_;  // per vertex: predecessors not yet done
    std::vector<bool> isDone_;            // per vertex
    std::vector<std::uint32_t> ready_;    // min-heap of behaviours that became ready
    std::vector<std::uint32_t> firing_;   // group vertices whose predecessors are all done
    // Cycle mode: strongly connected components, per component its behaviours and the edges into
    // it from other components whose source is not yet done, and a min-heap of the behaviours of
    // components that wait on nothing outside.
    bool cycleMode_ = false;
    std::vector<std::uint32_t> component_;
    std::vector<std::uint32_t> componentBegin_, componentMembers_, fill_;
    std::vector<std::uint32_t> outside_;
    std::vector<std::uint32_t> candidates_;
    std::vector<std::uint32_t> tarjanIndex_, tarjanLow_, tarjanStack_;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> calls_;  // (vertex, next successor)

    std::vector<std::uint32_t> order_;
    bool brokeCycle_ = false;
    std::size_t graphSize_ = 0;
};

}  // namespace sg
