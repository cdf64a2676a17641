// What the frame order costs (src/scene/frame_order.hpp, "Cost"): the graph it sorts stays linear
// in the behaviours and references where an edge per pair or per behaviour on a path would not,
// counted, not timed, so that a quadratic graph fails an assertion rather than a timeout; and
// the orders of those scenes at that size.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "behaviour_support.hpp"
#include "scene/frame_order.hpp"
#include "sg/scene/scene.hpp"
#include "sg/scene/transform_tree.hpp"

namespace sg {
namespace {

using test::Recorder;

// The graph's vertices and edges per behaviour and reference, at most, in the scenes below: they
// come to 3 to 6 (each behaviour a vertex, the reader node's two chain vertices per behaviour and
// the edges into them, one or two interval vertices and two edges per node of the chain, and a
// reader's edges from the chain vertices around it and from its interval's two vertices).
constexpr std::size_t kPerItem = 8;

struct Graph {
    std::size_t behaviours = 0, references = 0, size = 0;
    bool bounded(std::size_t perItem = kPerItem) const {
        return size <= perItem * (behaviours + references);
    }
};

void PrintTo(const Graph& g, std::ostream* os) {
    *os << g.size << " for " << g.behaviours << " behaviours and " << g.references << " references";
}

// A node with `readers` behaviours that read it, and a child with one more behaviour: each reader
// waits on all the other readers.
Graph ownNode(int readers) {
    TransformTree tree;
    const Transform node = tree.create("N");
    const Transform kid = tree.create("Kid", node);
    FrameOrder order;
    for (int i = 0; i < readers; ++i) {
        order.addBehaviour(node.handle());
        order.addReference(node);
    }
    order.addBehaviour(kid.handle());
    order.compute(tree);
    return {order.behaviourCount(), std::size_t(readers), order.graphSize()};
}

// A chain `depth` deep with a behaviour on every node, and `readers` more behaviours on its top,
// reading nodes of the chain below: the bottom (`anyDepth` false) or each a different depth.
Graph ownSubtree(int depth, int readers, bool anyDepth) {
    TransformTree tree;
    std::vector<Transform> chain{tree.create("Top")};
    for (int i = 1; i < depth; ++i)
        chain.push_back(tree.create("", chain.back()));
    FrameOrder order;
    order.addBehaviour(chain[0].handle());
    for (int i = 0; i < readers; ++i) {
        order.addBehaviour(chain[0].handle());
        order.addReference(anyDepth ? chain[std::size_t(1 + i % (depth - 1))] : chain.back());
    }
    for (int i = 1; i < depth; ++i)
        order.addBehaviour(chain[std::size_t(i)].handle());
    order.compute(tree);
    return {order.behaviourCount(), std::size_t(readers), order.graphSize()};
}

// With an edge per pair of readers this was quadratic (10000 readers: 10^8 edges, 6 s and 1.2 GB
// a frame).
TEST(FrameOrderCost, ReadersOfTheirOwnNodeMakeALinearGraph) {
    for (const int readers : {2, 10, 100, 1000, 3000}) {
        const Graph g = ownNode(readers);
        EXPECT_GT(g.size, 0u) << readers << " readers: the scene needs a sort";
        EXPECT_TRUE(g.bounded()) << readers << " readers: " << ::testing::PrintToString(g);
    }
}

// With an edge per behaviour on the path from the target up to the reader's node this was
// quadratic (1000 readers of the bottom of a 1000-deep chain: 10^6 edges, 7 ms a frame; 10000
// of a 10000-deep one: 10^8 edges, 2.2 s and 1.2 GB).
TEST(FrameOrderCost, ReadersOfTheirOwnSubtreeMakeALinearGraph) {
    for (const auto& [depth, readers] : std::vector<std::pair<int, int>>{
             {2, 1}, {10, 10}, {100, 100}, {1000, 1000}, {300, 3000}}) {
        for (const bool anyDepth : {false, true}) {
            const Graph g = ownSubtree(depth, readers, anyDepth);
            EXPECT_GT(g.size, 0u) << depth << " deep: the scene needs a sort";
            EXPECT_TRUE(g.bounded()) << readers << " readers of a " << depth << "-deep chain"
                                     << (anyDepth ? " at every depth" : " at its bottom") << ": "
                                     << ::testing::PrintToString(g);
        }
    }
}

// What the readers on every node of a chain read, each below its own node.
enum class Below { Bottom, Farther1000, Anywhere };

// On every node of `chain`, a reader of a node below it (`Below`), after a behaviour that reads
// nothing when `movers`. The graph counted against the behaviours and the nodes. `order` is kept
// from one call to the next, as a Scene keeps its own.
Graph readersEverywhere(TransformTree& tree, const std::vector<Transform>& chain, FrameOrder& order,
                        bool movers, Below below) {
    const int depth = int(chain.size());
    order.clear();
    std::uint32_t random = 12345;
    for (int i = 0; i < depth; ++i) {
        if (movers)
            order.addBehaviour(chain[std::size_t(i)].handle());
        order.addBehaviour(chain[std::size_t(i)].handle());
        random = random * 1664525u + 1013904223u;
        const int target = below == Below::Bottom ? depth - 1
                           : below == Below::Farther1000
                               ? std::min(i + 1000, depth - 1)
                               : i + int((random >> 8) % unsigned(depth - i));
        order.addReference(chain[std::size_t(target)]);
    }
    order.compute(tree);
    return {order.behaviourCount(), chain.size(), order.graphSize()};
}

// A reader on every node of a deep chain, each reading far below its own node: no two paths the
// same, so an edge per behaviour on each (or a vertex per node on each) was quadratic (a
// 10,000-deep chain with a behaviour and a reader of the bottom on each node: 10^8 edges, 13 s;
// 100,000 deep would be 10^10). Laid out as intervals of a line, paths that end together or are
// as long as one another make a linear graph (frame_order_paths.cpp): some 6 to 9 per behaviour
// and reference here (each node's done vertex and chain vertices as before, and two or three
// table vertices per node, each with an edge from each behaviour of its node and one from the
// vertex before it), counted against 12. Paths of any length make O(log) per item (16 here),
// counted against 2 log2 of the depth, 34.
constexpr std::size_t kPerItemOnAChain = 12;

TEST(FrameOrderCost, ReadersOnEveryNodeOfAChainReadingBelowMakeALinearGraph) {
    constexpr int kDepth = 100000;
    constexpr std::size_t kLog2Depth = 17;
    TransformTree tree;
    std::vector<Transform> chain{tree.create("Top")};
    for (int i = 1; i < kDepth; ++i)
        chain.push_back(tree.create("", chain.back()));
    (void)tree.hierarchyOrder();  // the layout compute() needs, which a Scene's walk leaves
    FrameOrder order;
    struct Case {
        bool movers;
        Below below;
        std::size_t perItem;
        const char* what;
    };
    for (const Case& c : {
             Case{false, Below::Bottom, kPerItemOnAChain, "a reader of the bottom on each node"},
             Case{true, Below::Bottom, kPerItemOnAChain, "a mover and a reader of the bottom"},
             Case{true, Below::Farther1000, kPerItemOnAChain, "a mover and a reader 1000 below"},
             Case{true, Below::Anywhere, 2 * kLog2Depth, "a mover and a reader anywhere below"},
         }) {
        const Graph g = readersEverywhere(tree, chain, order, c.movers, c.below);
        EXPECT_GT(g.size, 0u) << c.what << ": the scene needs a sort";
        EXPECT_TRUE(g.bounded(c.perItem)) << c.what << ": " << ::testing::PrintToString(g);
    }
}

// Logs as Recorder does, and reads one node through a reference parameter.
class CostFollower : public Behaviour {
  public:
    CostFollower(std::vector<std::string>& log, std::string label)
        : log_(log), label_(std::move(label)) {}
    NodeReference target;
    std::string_view typeName() const override { return "CostFollower"; }
    std::vector<Parameter> parameters() override { return {{"target", &target, "a node"}}; }
    void start(BehaviourContext&) override { log_.push_back("start " + label_); }
    void update(BehaviourContext&) override { log_.push_back("update " + label_); }

  private:
    std::vector<std::string>& log_;
    std::string label_;
};

// Many behaviours on one node that all read that node: each waits on all the others, one cycle
// broken at each in turn: hierarchy order, every reader but the last late; the child's behaviour,
// ready from the start, first.
TEST(SceneFrameOrder, ManyReadersOfTheirOwnNodeRunInHierarchyOrder) {
    constexpr int kReaders = 10000;
    Scene scene;
    std::vector<std::string> log;
    const Transform node = scene.create("N");
    for (int i = 0; i < kReaders; ++i)
        scene.addBehaviour<CostFollower>(node, log, std::to_string(i)).target.node = node;
    scene.addBehaviour<Recorder>(scene.create("Kid", node), log, "kid");
    const std::vector<Scene::LateReference> late = scene.lateReferences();
    ASSERT_EQ(late.size(), std::size_t(kReaders - 1));
    EXPECT_EQ(late.front().mover, node);
    Input input;
    for (int frame = 0; frame < 3; ++frame) {
        log.clear();
        scene.step(0.1, input);
        // The first frame's start() calls, then every frame's update() calls.
        ASSERT_EQ(log.size(), std::size_t((frame == 0 ? 2 : 1) * (kReaders + 1)));
        const std::size_t updates = frame == 0 ? kReaders + 1 : 0;
        EXPECT_EQ(log[updates], "update kid");
        for (int i = 0; i < kReaders; ++i)
            ASSERT_EQ(log[updates + 1 + i], "update " + std::to_string(i));
    }
}

// Many readers on the top of a deep chain, reading its bottom: they wait on the whole chain, and
// on one another (each on the top's other behaviours): the chain first, then the readers in
// hierarchy order, every one but the last late for the top.
TEST(SceneFrameOrder, ManyReadersOfTheBottomOfTheirChainRunAfterIt) {
    constexpr int kDepth = 2000, kReaders = 2000;
    Scene scene;
    std::vector<std::string> log;
    std::vector<Transform> chain{scene.create("Top")};
    for (int i = 1; i < kDepth; ++i)
        chain.push_back(scene.create("", chain.back()));
    for (int i = 0; i < kReaders; ++i)
        scene.addBehaviour<CostFollower>(chain[0], log, "r" + std::to_string(i)).target.node =
            chain.back();
    for (int i = 0; i < kDepth; ++i)
        scene.addBehaviour<Recorder>(chain[std::size_t(i)], log, "c" + std::to_string(i));
    const std::vector<Scene::LateReference> late = scene.lateReferences();
    ASSERT_EQ(late.size(), std::size_t(kReaders - 1));
    EXPECT_EQ(late.front().mover, chain[0]);
    Input input;
    scene.step(0.1, input);
    log.clear();
    scene.step(0.1, input);
    ASSERT_EQ(log.size(), std::size_t(kDepth + kReaders));
    for (int i = 0; i < kDepth; ++i)
        ASSERT_EQ(log[std::size_t(i)], "update c" + std::to_string(i));
    for (int i = 0; i < kReaders; ++i)
        ASSERT_EQ(log[std::size_t(kDepth + i)], "update r" + std::to_string(i));
}

// A reader of the bottom on every node of a deep chain, after a mover on each: each reader waits
// on all the movers and on every other reader, one cycle. The movers first, then the readers in
// hierarchy order, each but the last late for the bottom's reader.
TEST(SceneFrameOrder, ReadersOfTheBottomOnEveryNodeOfAChainRunAfterTheMovers) {
    constexpr int kDepth = 5000;
    Scene scene;
    std::vector<std::string> log;
    std::vector<Transform> chain{scene.create("Top")};
    for (int i = 1; i < kDepth; ++i)
        chain.push_back(scene.create("", chain.back()));
    for (int i = 0; i < kDepth; ++i) {
        scene.addBehaviour<Recorder>(chain[std::size_t(i)], log, "m" + std::to_string(i));
        scene.addBehaviour<CostFollower>(chain[std::size_t(i)], log, "r" + std::to_string(i))
            .target.node = chain.back();
    }
    const std::vector<Scene::LateReference> late = scene.lateReferences();
    ASSERT_EQ(late.size(), std::size_t(kDepth - 1));
    for (int i = 0; i + 1 < kDepth; ++i) {
        ASSERT_EQ(late[std::size_t(i)].readerNode, chain[std::size_t(i)]);
        ASSERT_EQ(late[std::size_t(i)].mover, chain.back());
    }
    Input input;
    scene.step(0.1, input);
    log.clear();
    scene.step(0.1, input);
    ASSERT_EQ(log.size(), std::size_t(2 * kDepth));
    for (int i = 0; i < kDepth; ++i) {
        ASSERT_EQ(log[std::size_t(i)], "update m" + std::to_string(i));
        ASSERT_EQ(log[std::size_t(kDepth + i)], "update r" + std::to_string(i));
    }
}

}  // namespace
}  // namespace sg
