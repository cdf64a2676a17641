// UpdateWorkers: every chunk runs exactly once, whoever runs it, and run() returns only when all
// have; a worker that is slow (or does not wake in time) changes who works, not the result.
#include "scene/update_workers.hpp"

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace sg {
namespace {

struct Counts {
    std::vector<std::atomic<int>> runs;
    bool slow = false;
    explicit Counts(std::size_t n) : runs(n) {}
};

void countChunk(void* context, std::size_t chunk) noexcept {
    Counts& counts = *static_cast<Counts*>(context);
    if (counts.slow && chunk % 7 == 0)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
    counts.runs[chunk].fetch_add(1, std::memory_order_relaxed);
}

TEST(UpdateWorkers, EveryChunkRunsOnceAndIsDoneOnReturn) {
    UpdateWorkers workers(2);
    EXPECT_EQ(workers.workers(), 2u);
    unsigned mostThreads = 0;
    for (int job = 0; job < 300; ++job) {
        const std::size_t count = std::size_t(job % 17);  // 0 chunks included
        Counts counts(count);
        counts.slow = job % 10 == 0;
        const unsigned threads = workers.run(count, &countChunk, &counts);
        EXPECT_GE(threads, 1u);
        EXPECT_LE(threads, 3u);
        mostThreads = std::max(mostThreads, threads);
        for (std::size_t c = 0; c < count; ++c)
            ASSERT_EQ(counts.runs[c].load(), 1) << "job " << job << ", chunk " << c;
    }
    EXPECT_GE(mostThreads, 1u);
}

TEST(UpdateWorkers, NoWorkersMeansTheCallerDoesItAll) {
    UpdateWorkers workers(0);
    Counts counts(5);
    EXPECT_EQ(workers.run(5, &countChunk, &counts), 1u);
    for (auto& runs : counts.runs)
        EXPECT_EQ(runs.load(), 1);
}

// Spinning between runs (and after expect()) changes when workers join, never what runs.
TEST(UpdateWorkers, SpinningWorkersStillRunEveryChunkOnce) {
    UpdateWorkers workers(2);
    for (int job = 0; job < 200; ++job) {
        if (job % 3 == 0)
            workers.expect(std::chrono::microseconds(job % 2 == 0 ? 0 : 500));
        const std::size_t count = std::size_t(job % 13);
        Counts counts(count);
        counts.slow = job % 11 == 0;
        workers.run(count, &countChunk, &counts, std::chrono::microseconds(job % 4 * 100));
        for (std::size_t c = 0; c < count; ++c)
            ASSERT_EQ(counts.runs[c].load(), 1) << "job " << job << ", chunk " << c;
    }
}

// A worker that has just been woken to spin (expect()) or is spinning after a run stops at once
// when the workers are destroyed: destruction does not wait out the spin.
TEST(UpdateWorkers, StopsWhileSpinning) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 10; ++i) {
        UpdateWorkers workers(2);
        Counts counts(4);
        workers.run(4, &countChunk, &counts, std::chrono::seconds(10));
        workers.expect(std::chrono::seconds(10));
    }
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10))
        << "ten destructions, each of which would otherwise wait out a 10 s spin";
}

TEST(UpdateWorkers, StopsWhileParked) {
    for (int i = 0; i < 20; ++i) {
        UpdateWorkers workers(3);  // destroyed at once, workers possibly not yet waiting
        if (i % 2 == 0) {
            Counts counts(8);
            workers.run(8, &countChunk, &counts);
        }
    }
    SUCCEED();
}

}  // namespace
}  // namespace sg
