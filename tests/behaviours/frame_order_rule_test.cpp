// The frame order against its rule written out directly (src/scene/frame_order.hpp), not against
// the sorter's own bookkeeping: random scenes, small ones of any shape and deeper ones whose
// references mostly point into their reader's own subtree.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "behaviour_support.hpp"
#include "sg/scene/scene.hpp"

namespace sg {
namespace {

using test::Follower;
using test::Recorder;

struct SceneShape {
    int maxNodes;
    int maxBehaviours;
    int chainPercent;       // the chance that a node's parent is the node made just before it
    int ownSubtreePercent;  // the chance that a target is in its reader's own subtree
};

// Random scenes of `shape`: nodes in random trees, behaviours each a Recorder or a Follower of one
// or two random nodes. Each is checked against the rule:
// - R waits on B when B != R is on a node R references or on an ancestor of it;
// - the order is Kahn's, taking the first ready behaviour in hierarchy order; when none is ready,
//   the first in hierarchy order of those whose cycle (strongly connected component of "waits
//   on") waits on nothing outside it left undone runs next;
// - lateReferences() lists exactly the references read before something they wait on, and each
//   one listed is on a cycle, with the last of those to run as its mover.
// The seeds are fixed, so a failure repeats.
void checkRandomScenes(std::uint32_t seed, int rounds, const SceneShape& shape) {
    std::mt19937 random(seed);
    const auto below = [&](int n) { return int(random() % unsigned(n)); };
    // A percent of 0 draws nothing, so those scenes are the ones the seed always gave.
    const auto chance = [&](int percent) { return percent > 0 && below(100) < percent; };
    for (int round = 0; round < rounds; ++round) {
        SCOPED_TRACE("round " + std::to_string(round));
        Scene scene;
        std::vector<std::string> log;
        std::vector<Transform> nodes;
        const int nodeCount = 1 + below(shape.maxNodes);
        for (int i = 0; i < nodeCount; ++i) {
            const int parent = i > 0 && chance(shape.chainPercent) ? i - 1 : below(i + 1) - 1;
            nodes.push_back(scene.create("N" + std::to_string(i),
                                         parent < 0 ? Transform() : nodes[std::size_t(parent)]));
        }
        struct Made {
            Behaviour* behaviour;
            Transform node;
            std::vector<Transform> targets;
        };
        std::vector<Made> made;
        const auto pickTarget = [&](const Transform& reader) {
            if (chance(shape.ownSubtreePercent)) {
                std::vector<Transform> inside;
                for (const Transform& node : nodes) {
                    if (node.isChildOf(reader))
                        inside.push_back(node);
                }
                return inside[std::size_t(below(int(inside.size())))];
            }
            return nodes[std::size_t(below(nodeCount))];
        };
        const int behaviourCount = 1 + below(shape.maxBehaviours);
        for (int i = 0; i < behaviourCount; ++i) {
            const Transform node = nodes[std::size_t(below(nodeCount))];
            const std::string label = std::to_string(i);
            if (below(3) == 0) {
                made.push_back({&scene.addBehaviour<Recorder>(node, log, label), node, {}});
                continue;
            }
            Follower& f = scene.addBehaviour<Follower>(node, log, label);
            f.target.node = pickTarget(node);
            if (below(4) == 0)
                f.second.node = pickTarget(node);
            std::vector<Transform> targets{f.target.node};
            if (f.second.node)
                targets.push_back(f.second.node);
            made.push_back({&f, node, targets});
        }
        const std::size_t count = made.size();
        // Hierarchy order of the behaviours: nodes in preorder, each node's in the order added.
        std::vector<std::size_t> hierarchy;  // indices into made
        for (const Transform node : scene.transforms().hierarchyOrder()) {
            for (const Behaviour* b : scene.behavioursOf(node)) {
                for (std::size_t m = 0; m < count; ++m) {
                    if (made[m].behaviour == b)
                        hierarchy.push_back(m);
                }
            }
        }
        ASSERT_EQ(hierarchy.size(), count);
        // waits[r][t]: what reference t of behaviour r waits on.
        const auto movers = [&](std::size_t reader, const Transform& target) {
            std::vector<std::size_t> out;
            for (std::size_t m = 0; m < count; ++m) {
                if (m != reader && target.isChildOf(made[m].node))
                    out.push_back(m);
            }
            return out;
        };
        std::vector<std::vector<std::vector<std::size_t>>> waits(count);
        std::vector<std::vector<bool>> edge(count, std::vector<bool>(count, false));
        for (std::size_t r = 0; r < count; ++r) {
            for (const Transform& target : made[r].targets) {
                waits[r].push_back(movers(r, target));
                for (const std::size_t m : waits[r].back())
                    edge[m][r] = true;  // m before r
            }
        }
        // reach[a][b]: b waits, directly or not, on a.
        std::vector<std::vector<bool>> reach = edge;
        for (std::size_t k = 0; k < count; ++k)
            for (std::size_t a = 0; a < count; ++a)
                for (std::size_t b = 0; b < count; ++b)
                    if (reach[a][k] && reach[k][b])
                        reach[a][b] = true;
        bool cyclic = false;
        for (std::size_t a = 0; a < count; ++a)
            cyclic = cyclic || reach[a][a];
        const auto sameCycle = [&](std::size_t a, std::size_t b) {
            return a == b || (reach[a][b] && reach[b][a]);
        };

        // The order the rule gives.
        std::vector<std::size_t> expected;
        std::vector<bool> done(count, false);
        const auto readyIf = [&](const auto& ready) {
            for (const std::size_t m : hierarchy) {
                if (!done[m] && ready(m)) {
                    done[m] = true;
                    expected.push_back(m);
                    return true;
                }
            }
            return false;
        };
        while (expected.size() < count) {
            const bool ran = readyIf([&](std::size_t m) {
                for (std::size_t w = 0; w < count; ++w) {
                    if (edge[w][m] && !done[w])
                        return false;
                }
                return true;
            });
            if (ran)
                continue;
            const bool broke = readyIf([&](std::size_t m) {  // waits only on its own cycle
                for (std::size_t c = 0; c < count; ++c) {
                    if (!sameCycle(c, m))
                        continue;
                    for (std::size_t w = 0; w < count; ++w) {
                        if (edge[w][c] && !done[w] && !sameCycle(w, m))
                            return false;
                    }
                }
                return true;
            });
            ASSERT_TRUE(broke) << "the rule left nothing to run";
        }

        const std::vector<Scene::LateReference> late = scene.lateReferences();
        Input input;
        scene.step(0.1, input);  // the start() pass, then the update() pass
        log.clear();
        scene.step(0.1, input);
        ASSERT_EQ(log.size(), count);
        std::vector<std::size_t> position(count);
        std::vector<std::size_t> ran;
        for (std::size_t k = 0; k < log.size(); ++k) {
            const std::size_t m = std::stoul(log[k].substr(std::string("update ").size()));
            position[m] = k;
            ran.push_back(m);
        }
        EXPECT_EQ(ran, expected);
        std::size_t listedCount = 0;
        for (std::size_t r = 0; r < count; ++r) {
            for (std::size_t t = 0; t < waits[r].size(); ++t) {
                const NodeReference* reference =
                    t == 0 ? &static_cast<Follower*>(made[r].behaviour)->target
                           : &static_cast<Follower*>(made[r].behaviour)->second;
                const auto listed = std::find_if(late.begin(), late.end(), [&](const auto& l) {
                    return l.reader == made[r].behaviour && l.reference == reference;
                });
                std::size_t lastMover = r;
                for (const std::size_t m : waits[r][t]) {
                    if (position[m] > position[lastMover])
                        lastMover = m;
                }
                if (listed == late.end()) {
                    EXPECT_EQ(lastMover, r) << "behaviour " << r << " reads before " << lastMover;
                    continue;
                }
                ++listedCount;
                ASSERT_NE(lastMover, r) << "behaviour " << r << " listed late but is not";
                EXPECT_TRUE(reach[r][lastMover]) << "behaviour " << r << " late off any cycle";
                EXPECT_EQ(listed->reader, made[r].behaviour);
                EXPECT_EQ(listed->readerNode, made[r].node);
                EXPECT_EQ(listed->mover, made[lastMover].node);
            }
        }
        EXPECT_EQ(listedCount, late.size());
        if (!cyclic) {
            EXPECT_TRUE(late.empty());
        }
    }
}

// Small scenes of any shape: up to 7 nodes, up to 10 behaviours, targets anywhere. A random
// checker of this kind found a cycle broken before the cycle it waited on (the test
// ACycleWaitingOnAnotherIsBrokenAfterIt, tests/behaviours/frame_order_test.cpp); it fails with
// hierarchy order kept, and with cycles broken at the first behaviour left.
TEST(SceneFrameOrder, RandomScenesKeepTheRule) {
    checkRandomScenes(20261224, 3000, {7, 10, 0, 0});
}

// Deeper trees (mostly chains) whose readers mostly read their own node or below it, many to a
// node: paths from a target up to its reader's node shared by several readers, on one node and on
// nodes above one another, with cycles through the reader's own node.
TEST(SceneFrameOrder, RandomScenesReadingTheirOwnSubtreeKeepTheRule) {
    checkRandomScenes(20260101, 1500, {12, 16, 70, 80});
}

// Longer chains, a few branches, readers mostly of their own subtree on many of their nodes: the
// paths from a target up to its reader's node go over heavy paths and light edges, and their
// intervals straddle the midpoints of blocks of every level up to 5 (frame_order_paths.cpp).
TEST(SceneFrameOrder, RandomLongChainsReadingTheirOwnSubtreeKeepTheRule) {
    checkRandomScenes(20260103, 300, {48, 48, 85, 85});
}

// Bushier trees, the same readers: more light edges, so paths of several heavy paths.
TEST(SceneFrameOrder, RandomBranchingTreesReadingTheirOwnSubtreeKeepTheRule) {
    checkRandomScenes(20260104, 300, {40, 40, 40, 85});
}

// Few nodes, many behaviours: most nodes hold several readers of their own subtree.
TEST(SceneFrameOrder, CrowdedRandomScenesReadingTheirOwnSubtreeKeepTheRule) {
    checkRandomScenes(20260102, 1000, {4, 20, 50, 85});
}

}  // namespace
}  // namespace sg
