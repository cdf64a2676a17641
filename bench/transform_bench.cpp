// transform_bench: how fast TransformTree keeps world matrices, in nodes per second.
//
// Cases update/<shape>/<nodes>/<full|dirty>:
//   shapes  balanced  8 children per node, filled breadth-first (depth 7 at 1M)
//           chains    chains of 1000 nodes under one root
//           flat      every node a child of one root
//   full    updateAll(): every world matrix recomputed (three.js' updateMatrixWorld(true))
//   dirty   one frame: new local position and rotation on 1% of the nodes, picked at random,
//           then update(). Only update() is timed: it is the world-matrix update of that frame.
// items_per_second counts all N nodes in both modes, so full/dirty times compare directly.
// Cases move/<shape>/<nodes> time the edits of a dirty frame alone (setLocalPositionAndRotation
// on 1% of the nodes; the update after them untimed), so that the whole frame is on record too:
// items_per_second counts the edits there.
// Counters: bytes_per_node (TransformTree::memoryBytes() / N), recomputed (world matrices the
// update computed / N: in a balanced tree a moved node drags its subtree along), threads.
// Timings are wall-clock (the update may use several threads).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "sg/scene/transform_tree.hpp"

namespace {

enum class Shape { Balanced, Chains, Flat };

const char* shapeName(Shape shape) {
    switch (shape) {
        case Shape::Balanced:
            return "balanced";
        case Shape::Chains:
            return "chains";
        case Shape::Flat:
            return "flat";
    }
    return "?";
}

glm::quat randomRotation(std::mt19937& random) {
    std::normal_distribution<float> normal;
    return glm::normalize(
        glm::quat(normal(random), normal(random), normal(random), normal(random)));
}

// One tree and the precomputed edits of a few dirty frames. Built outside the timing and kept
// for the next case of the same shape and size.
struct Scene {
    static constexpr int kFrames = 8;
    Shape shape;
    int size;
    sg::TransformTree tree;
    std::vector<sg::Transform> nodes;
    // The node itself, not its index: a behaviour holds its own Transform, so looking it up in
    // `nodes` would add a cache miss per edit that real frames do not have.
    struct Edit {
        sg::Transform node;
        glm::vec3 position;
        glm::quat rotation;
    };
    std::vector<Edit> frames[kFrames];
    std::vector<sg::TransformTree::LocalPose> poses[kFrames];  // the same edits, for a batch

    Scene(Shape shape_, int size_) : shape(shape_), size(size_) {
        std::mt19937 random(12345u + unsigned(size));
        std::uniform_real_distribution<float> offset(-1.0f, 1.0f), scale(0.9f, 1.1f);
        tree.reserve(std::size_t(size));
        nodes.reserve(std::size_t(size));
        for (int i = 0; i < size; ++i) {
            sg::Transform parent;
            if (i > 0) {
                switch (shape) {
                    case Shape::Balanced:
                        parent = nodes[std::size_t((i - 1) / 8)];
                        break;
                    case Shape::Chains:
                        parent = (i - 1) % 1000 == 0 ? nodes[0] : nodes[std::size_t(i - 1)];
                        break;
                    case Shape::Flat:
                        parent = nodes[0];
                        break;
                }
            }
            sg::Transform t = tree.create("node", parent);
            t.setLocalPositionAndRotation({offset(random), offset(random), offset(random)},
                                          randomRotation(random));
            t.setLocalScale({scale(random), scale(random), scale(random)});
            nodes.push_back(t);
        }
        tree.update();  // the relayout of the breadth-first build happens here, untimed
        std::uniform_int_distribution<int> pick(0, size - 1);
        for (auto& frame : frames) {
            for (int k = 0; k < size / 100; ++k) {
                frame.push_back({nodes[std::size_t(pick(random))],
                                 {offset(random), offset(random), offset(random)},
                                 randomRotation(random)});
            }
        }
        for (int f = 0; f < kFrames; ++f) {
            for (const Edit& edit : frames[f])
                poses[f].push_back({edit.node.handle(), edit.position, edit.rotation});
        }
    }
};

Scene& scene(Shape shape, int size) {
    static std::unique_ptr<Scene> current;
    if (!current || current->shape != shape || current->size != size) {
        current.reset();  // free the previous tree first
        current = std::make_unique<Scene>(shape, size);
    }
    return *current;
}

void reportCounters(benchmark::State& state, Scene& s, double recomputed) {
    state.SetItemsProcessed(std::int64_t(state.iterations()) * s.size);
    state.counters["bytes_per_node"] = double(s.tree.memoryBytes()) / s.size;
    state.counters["recomputed"] = recomputed / double(state.iterations()) / s.size;
    state.counters["threads"] = s.tree.lastUpdateStats().threads;
}

void fullUpdate(benchmark::State& state, Shape shape, int size) {
    Scene& s = scene(shape, size);
    double recomputed = 0;
    for (auto _ : state) {
        s.tree.updateAll();
        recomputed += double(s.tree.lastUpdateStats().recomputed);
    }
    reportCounters(state, s, recomputed);
}

void applyEdits(const std::vector<Scene::Edit>& edits) {
    for (const Scene::Edit& edit : edits) {
        sg::Transform node = edit.node;
        node.setLocalPositionAndRotation(edit.position, edit.rotation);
    }
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void dirtyFrame(benchmark::State& state, Shape shape, int size) {
    Scene& s = scene(shape, size);
    double recomputed = 0;
    int frame = 0;
    for (auto _ : state) {
        applyEdits(s.frames[frame]);
        const auto start = std::chrono::steady_clock::now();
        s.tree.update();
        state.SetIterationTime(secondsSince(start));
        recomputed += double(s.tree.lastUpdateStats().recomputed);
        frame = (frame + 1) % Scene::kFrames;
    }
    reportCounters(state, s, recomputed);
}

void moves(benchmark::State& state, Shape shape, int size) {
    Scene& s = scene(shape, size);
    int frame = 0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        applyEdits(s.frames[frame]);
        state.SetIterationTime(secondsSince(start));
        s.tree.update();
        frame = (frame + 1) % Scene::kFrames;
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * (size / 100));
}

void batchMoves(benchmark::State& state, Shape shape, int size) {
    Scene& s = scene(shape, size);
    int frame = 0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        s.tree.setLocalPoses(s.poses[frame]);
        state.SetIterationTime(secondsSince(start));
        s.tree.update();
        frame = (frame + 1) % Scene::kFrames;
    }
    state.SetItemsProcessed(std::int64_t(state.iterations()) * (size / 100));
}

const bool registered = [] {
    for (Shape shape : {Shape::Balanced, Shape::Chains, Shape::Flat}) {
        for (int size : {1000, 100000, 1000000}) {
            const std::string name =
                std::string("update/") + shapeName(shape) + "/" + std::to_string(size) + "/";
            benchmark::RegisterBenchmark((name + "full").c_str(), fullUpdate, shape, size)
                ->Unit(benchmark::kMicrosecond)
                ->UseRealTime();
            benchmark::RegisterBenchmark((name + "dirty").c_str(), dirtyFrame, shape, size)
                ->Unit(benchmark::kMicrosecond)
                ->UseManualTime();
            benchmark::RegisterBenchmark(
                (std::string("move/") + shapeName(shape) + "/" + std::to_string(size)).c_str(),
                moves, shape, size)
                ->Unit(benchmark::kMicrosecond)
                ->UseManualTime();
            benchmark::RegisterBenchmark(
                (std::string("move_batch/") + shapeName(shape) + "/" + std::to_string(size))
                    .c_str(),
                batchMoves, shape, size)
                ->Unit(benchmark::kMicrosecond)
                ->UseManualTime();
        }
    }
    return true;
}();

}  // namespace

BENCHMARK_MAIN();
