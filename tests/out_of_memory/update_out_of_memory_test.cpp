// TransformTree::update(), updateAll() and create() when an allocation fails: std::bad_alloc
// reaches the caller; no world matrix is left stale (reads right after the failure and after a
// retry match a tree that never failed, bit for bit); a failure on a helper thread does not end
// the program; a failed create() leaves the tree as it was. Each case fails its first
// allocation, then its second, and so on, until the code needs no more than it is given.
//
// This executable replaces the global allocation functions (hence its own executable): they fail
// the allocation that failAfter() names, once, on whichever thread makes it.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>
#include <vector>

#include "sg/scene/transform_tree.hpp"

namespace {

// Allocations still to succeed before one fails; negative: none fails.
std::atomic<long> allocationsBeforeFailure{-1};

void* allocate(std::size_t size, std::size_t alignment) {
    if (allocationsBeforeFailure.load(std::memory_order_relaxed) >= 0 &&
        allocationsBeforeFailure.fetch_sub(1, std::memory_order_relaxed) == 0)
        throw std::bad_alloc();
    size = size == 0 ? 1 : size;
    void* memory =
        alignment <= alignof(std::max_align_t)
            ? std::malloc(size)
            : std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment);
    if (memory == nullptr)
        throw std::bad_alloc();
    return memory;
}

}  // namespace

void* operator new(std::size_t size) {
    return allocate(size, 0);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
    return allocate(size, std::size_t(alignment));
}
void operator delete(void* memory) noexcept {
    std::free(memory);
}
void operator delete(void* memory, std::size_t) noexcept {
    std::free(memory);
}
void operator delete(void* memory, std::align_val_t) noexcept {
    std::free(memory);
}
void operator delete(void* memory, std::size_t, std::align_val_t) noexcept {
    std::free(memory);
}

namespace sg {
namespace {

void failAfter(long allocations) {
    allocationsBeforeFailure.store(allocations, std::memory_order_relaxed);
}
void failNone() {
    allocationsBeforeFailure.store(-1, std::memory_order_relaxed);
}

struct Case {
    const char* name;
    bool threads;      // helpers from a few nodes of work on
    bool restructure;  // the update relayouts first (setParent after the last update)
    bool updateAll;
};

const Case kCases[] = {
    {"first update, one thread", false, false, false},
    {"first update, threads", true, false, false},
    {"moves after a reparenting, one thread", false, true, false},
    {"moves after a reparenting, threads", true, true, false},
    {"updateAll, threads", true, false, true},
};

// A balanced tree (8 children per node) with distinct local poses, its nodes in creation order.
// With `restructure`, updated once, then edited so that the next update relayouts and has moves.
std::vector<Transform> build(TransformTree& tree, const Case& c) {
    TransformUpdateOptions options;
    options.maxThreads = c.threads ? 2 : 1;
    options.minNodesPerThread = 8;
    tree.setUpdateOptions(options);
    std::vector<Transform> nodes;
    for (int i = 0; i < 700; ++i) {
        Transform node = tree.create("n" + std::to_string(i),
                                     i == 0 ? Transform{} : nodes[std::size_t(i - 1) / 8]);
        const float f = float(i);
        node.setLocalPositionAndRotation(
            {0.01f * f, 1.0f - 0.002f * f, 0.5f},
            glm::normalize(glm::quat(1.0f, 0.001f * f, -0.002f * f, 0.003f * f)));
        node.setLocalScale({1.0f + 0.0001f * f, 1.0f, 0.999f});
        nodes.push_back(node);
    }
    if (c.restructure) {
        tree.update();
        for (int i = 9; i < 700; i += 61)
            nodes[std::size_t(i)].setParent(nodes[std::size_t(i) - 8]);
        for (int i = 3; i < 700; i += 7)
            nodes[std::size_t(i)].setLocalPosition({0.25f, -0.5f, 0.03f * float(i)});
    }
    return nodes;
}

void update(TransformTree& tree, const Case& c) {
    if (c.updateAll) {
        tree.updateAll();
    } else {
        tree.update();
    }
}

// World matrices, read through the API: cached ones, or composed where moves are pending.
std::vector<glm::mat4> worlds(const std::vector<Transform>& nodes) {
    std::vector<glm::mat4> out;
    out.reserve(nodes.size());
    for (const Transform& node : nodes)
        out.push_back(node.localToWorldMatrix());
    return out;
}

// The first node whose world matrix differs from `expected` in any bit, or -1.
long firstDifference(const std::vector<Transform>& nodes, const std::vector<glm::mat4>& expected) {
    const std::vector<glm::mat4> actual = worlds(nodes);
    for (std::size_t i = 0; i < actual.size(); ++i) {
        if (std::memcmp(&actual[i], &expected[i], sizeof(glm::mat4)) != 0)
            return long(i);
    }
    return -1;
}

TEST(UpdateOutOfMemory, EveryFailedAllocationLeavesTheTreeRight) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(c.name);
        TransformTree reference;
        const std::vector<Transform> referenceNodes = build(reference, c);
        update(reference, c);
        const std::vector<glm::mat4> expected = worlds(referenceNodes);

        long failed = 0;
        for (long k = 0;; ++k) {
            ASSERT_LT(k, 10000) << "the update never ran out of allocations to fail";
            TransformTree tree;
            const std::vector<Transform> nodes = build(tree, c);
            bool threw = false;
            failAfter(k);
            try {
                update(tree, c);
            } catch (const std::bad_alloc&) {
                threw = true;
            }
            failNone();
            if (!threw) {
                EXPECT_EQ(firstDifference(nodes, expected), -1) << "with allocation " << k;
                break;
            }
            ++failed;
            EXPECT_EQ(firstDifference(nodes, expected), -1)
                << "read right after allocation " << k << " failed";
            update(tree, c);
            EXPECT_EQ(firstDifference(nodes, expected), -1)
                << "after a retry of the update whose allocation " << k << " failed";
        }
        // Otherwise the case tests nothing: its update must allocate.
        EXPECT_GT(failed, 0);
        std::printf("%s: %ld allocations failed in turn\n", c.name, failed);
    }
}

// create(): a tree built breadth-first (each new node off the append path), then as chains
// (on it), with destroys (slots for reuse) between, by a script that each test run follows.
// Names stay short enough for no allocation of their own.
void createScript(TransformTree& tree, std::vector<Transform>& nodes, std::size_t& step) {
    for (; step < 400; ++step) {
        const std::size_t i = step;
        Transform parent;
        if (i > 0) {
            parent = i < 200 ? nodes[(i - 1) / 4] : nodes[i % 3 == 0 ? i - 50 : i - 1];
            if (!parent.alive())
                parent = nodes[0];
        }
        nodes.push_back(tree.create("n" + std::to_string(i), parent));
        nodes.back().setLocalPosition({0.1f * float(i), 0.0f, 1.0f});
        if (i % 37 == 36)
            tree.destroy(nodes[i - 20]);
    }
}

// Every node's name, parent's name, sibling index and world matrix, in hierarchy order.
std::string describeTree(TransformTree& tree) {
    std::string out;
    for (const Transform node : tree.hierarchyOrder()) {
        const glm::mat4 world = node.localToWorldMatrix();
        out += node.name() + " < " + (node.parent() ? node.parent().name() : "-") + " #" +
               std::to_string(node.siblingIndex()) + " x" + std::to_string(world[3][0]) + "\n";
    }
    return out;
}

TEST(CreateOutOfMemory, EveryFailedAllocationLeavesTheTreeAsItWas) {
    TransformTree reference;
    std::vector<Transform> referenceNodes;
    std::size_t step = 0;
    createScript(reference, referenceNodes, step);
    reference.update();
    const std::string expected = describeTree(reference);

    long failed = 0;
    for (long k = 0;; ++k) {
        ASSERT_LT(k, 10000) << "the script never ran out of allocations to fail";
        TransformTree tree;
        std::vector<Transform> nodes;
        nodes.reserve(400);  // the test's own vector allocates nothing while armed
        step = 0;
        bool threw = false;
        failAfter(k);
        try {
            createScript(tree, nodes, step);
        } catch (const std::bad_alloc&) {
            threw = true;
        }
        failNone();
        if (!threw)
            break;
        ++failed;
        // The failed create() left nothing behind: finishing the script gives the same tree.
        createScript(tree, nodes, step);
        tree.update();
        ASSERT_EQ(describeTree(tree), expected) << "allocation " << k << " failed at step " << step;
    }
    EXPECT_GT(failed, 0);
    std::printf("create: %ld allocations failed in turn\n", failed);
}

}  // namespace
}  // namespace sg
