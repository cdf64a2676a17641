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

void countChunk(void* context, std::size_t chunk) {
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
