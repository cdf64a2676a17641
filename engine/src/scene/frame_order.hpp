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
// the nodes from its target up to the reader's node. Where the paths of several references of
// one reader node meet, the rest of the way up is linked once, a vertex per node, that they
// share, and before that each path is an edge per behaviour on it, on no other path of that
// node: so each node with behaviours is linked at most once per reader node, not once per
// reader, and those references add O(n + G) per reader node at most. 1000 readers on the top of
// a 1000-deep chain, reading its bottom, link the chain once, not 1000 times; readers on 1000
// different nodes of one chain, each reading its bottom, still link it once per node, which is
// quadratic. A cycle adds one O(graph) pass to find the cycles. Nothing recurses (a million-deep
// chain is fine), and the buffers are kept from one compute() to the next, so a frame allocates
// only when it outgrows them.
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
        // Own subtree: it waits on the behaviours of the groups pathRun_[runBegin, runEnd), its
        // own part of the way up, then on path vertex `path` (kNone: none), the shared part.
        std::uint32_t runBegin = 0, runEnd = 0;
        std::uint32_t path = kNone;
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
    // Then the path vertices, for the groups that several paths into one reader node O's subtree
    // share, from n + doneGroup_.size() + chainVertices_: path vertex p, of group pathGroup_[p]
    // below O, is "the behaviours of that group and of the groups above it up to O (O excluded)
    // are done": it waits on its group's behaviours and on pathUp_[p], the one of the group above
    // (kNone: O is that group), which comes before it. Per group, for the reader node pathOwner_
    // whose climb passed it: pathClimber_, the reference that did, pathLinked_, whether it has a
    // path vertex, and pathAt_, that vertex, or else its place in pathRun_, the groups climbed.
    std::vector<std::uint32_t> pathGroup_, pathUp_, pathRun_;
    std::vector<std::uint32_t> pathOwner_, pathClimber_, pathAt_;  // per group
    std::vector<bool> pathLinked_;                                 // per group
    std::vector<std::uint32_t> pathClimb_;                         // buildPaths()' walk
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
