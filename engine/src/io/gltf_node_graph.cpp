#include "io/gltf_node_graph.hpp"

#include "sg/io/gltf_import.hpp"

namespace sg::gltf {

std::string linkProblem(const NodeLinks& links, std::size_t from, std::int64_t child) {
    const std::size_t n = links.parent.size();
    if (child < 0 || std::uint64_t(child) >= n)  // as checkIndex() says it
        return "node " + std::to_string(child) + " does not exist (there are " + str(n) + ")";
    if (std::size_t(child) == from)
        return "node " + str(from) + " is its own child";
    if (const int parent = links.parent[std::size_t(child)]; parent >= 0)
        return "node " + std::to_string(child) + " already has parent " + std::to_string(parent);
    return {};
}

void addLink(NodeLinks& links, std::size_t from, std::size_t k, std::size_t child) {
    links.parent[child] = int(from);
    links.link[child] = k;
}

std::vector<std::size_t> cycleEnds(const std::vector<int>& parent) {
    // Each node has at most one parent, so a cycle is a walk up that comes back to itself.
    const std::size_t n = parent.size();
    std::vector<std::size_t> ends;
    std::vector<char> state(n, 0);  // 0 unseen, 1 on the current walk, 2 known
    std::vector<std::size_t> walk;
    for (std::size_t start = 0; start < n; ++start) {
        walk.clear();
        std::size_t at = start;
        while (state[at] != 2) {
            if (state[at] == 1) {
                ends.push_back(at);
                break;
            }
            state[at] = 1;
            walk.push_back(at);
            if (parent[at] < 0)
                break;
            at = std::size_t(parent[at]);
        }
        for (std::size_t visited : walk)
            state[visited] = 2;  // each cycle is found once, by the walk that finds it
    }
    return ends;
}

void checkDepth(const NodeLinks& links, const Context& context) {
    const std::vector<int>& parent = links.parent;
    const std::size_t n = parent.size();
    std::vector<std::size_t> depth(n, 0);  // 0: not known yet
    std::vector<char> walked(n, 0);
    std::vector<std::size_t> walk;
    for (std::size_t start = 0; start < n; ++start) {
        walk.clear();
        for (std::size_t at = start; depth[at] == 0 && !walked[at];) {
            walked[at] = 1;
            walk.push_back(at);
            if (parent[at] < 0)
                break;
            at = std::size_t(parent[at]);
        }
        for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
            const int up = parent[*it];
            depth[*it] = up < 0 ? 1 : depth[std::size_t(up)] + 1;
            if (depth[*it] == kMaxGltfNodeDepth + 1) {
                context.check([&] {
                    context.fail(ptr("nodes", up, "children", links.link[*it]),
                                 "node " + str(*it) + " is at depth " + str(depth[*it]) +
                                     ", deeper than the " + str(kMaxGltfNodeDepth) +
                                     " levels a model may have");
                });
            }
        }
    }
}

}  // namespace sg::gltf
