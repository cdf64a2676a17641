// Private: the node hierarchy the children lists make, for the check before tinygltf
// (gltf_precheck.cpp, on the JSON) and the validator (gltf_validate.cpp, on tinygltf's model):
// one rule for which links count, one walk for cycles and one for depth, so that both stages see
// the same forest and say the same about it. Every walk is iterative and O(nodes + links): a
// chain of a million nodes is walked, not a stack overflow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "io/gltf_context.hpp"

namespace sg::gltf {

// The links that passed linkProblem(), added in file order (node by node, each children list in
// order): a node's first valid parent is its parent, later ones are refused.
struct NodeLinks {
    explicit NodeLinks(std::size_t nodes) : parent(nodes, -1), link(nodes, 0) {}
    std::vector<int> parent;        // -1: none (a root, or no link to it passed)
    std::vector<std::size_t> link;  // the position in the parent's children list
};

// Why node `from`'s link to `child` cannot be added ("node 9 does not exist (there are 3)",
// "node 1 is its own child", "node 0 already has parent 1"); empty when it can.
std::string linkProblem(const NodeLinks& links, std::size_t from, std::int64_t child);
// Adds the link from `from`'s children[k] to `child` (linkProblem() empty).
void addLink(NodeLinks& links, std::size_t from, std::size_t k, std::size_t child);

// Each cycle of the parent links once, by the node whose walk up finds it first (walks start at
// node 0, 1, ...): the node where the walk came back, whose parent link closes the cycle.
std::vector<std::size_t> cycleEnds(const std::vector<int>& parent);

// Every node at most kMaxGltfNodeDepth levels deep (roots at 1), in one pass up each chain that
// stops where the depth is known; each link to a node one level too deep is reported, as
// "/nodes/255/children/0: node 256 is at depth 257, deeper than the 256 levels a model may have"
// (so a long chain is reported once). Nodes on a cycle (collecting only) get some depth, never a
// loop.
void checkDepth(const NodeLinks& links, const Context& context);

}  // namespace sg::gltf
