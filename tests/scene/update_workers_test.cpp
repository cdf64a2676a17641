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

// A worker that is spinning after a run (and has been told by expect() to spin again) stops at
// once when the workers are destroyed: destruction does not wait out the spin. No clock is
// read: the spins last a day, so a destruction that waited one out would run into the ctest
// TIMEOUT of this test (tests/CMakeLists.txt, SG_CASE_TIMEOUT) and fail it. Each round runs
// jobs (with slow chunks, so that a worker has time to wake) until a worker took part: that
// worker then spins, as the destructor comes.
TEST(UpdateWorkers, StopsWhileSpinning) {
    constexpr auto kDay = std::chrono::hours(24);
    constexpr int kTries = 100;  // a worker joins the first job but on a very busy machine
    int destroyed = 0;
    for (int i = 0; i < 10; ++i) {
        {
            UpdateWorkers workers(2);
            ASSERT_EQ(workers.workers(), 2u);
            unsigned threads = 1;
            for (int t = 0; t < kTries && threads == 1; ++t) {
                Counts counts(64);
                counts.slow = true;
                threads = workers.run(64, &countChunk, &counts, kDay);
                for (std::size_t c = 0; c < 64; ++c)
                    ASSERT_EQ(counts.runs[c].load(), 1) << "round " << i << ", chunk " << c;
            }
            ASSERT_GE(threads, 2u)
                << "round " << i << ": no worker took part in " << kTries << " jobs";
            workers.expect(kDay);
        }
        ++destroyed;
    }
    EXPECT_EQ(destroyed, 10);
}

// Workers destroyed at once after they start (possibly before they wait), or parked after a
// run: the destructor returns (the loop completes), every chunk handed out before was run once,
// and none runs after the destruction.
TEST(UpdateWorkers, StopsWhileParked) {
    int destroyed = 0, runs = 0;
    for (int i = 0; i < 20; ++i) {
        Counts counts(8);
        {
            UpdateWorkers workers(3);
            ASSERT_EQ(workers.workers(), 3u);
            if (i % 2 == 0) {
                const unsigned threads = workers.run(8, &countChunk, &counts);
                EXPECT_GE(threads, 1u);
                EXPECT_LE(threads, 4u);
                ++runs;
            }
        }
        ++destroyed;
        for (std::size_t c = 0; c < 8; ++c)
            EXPECT_EQ(counts.runs[c].load(), i % 2 == 0 ? 1 : 0)
                << "round " << i << ", chunk " << c;
    }
    EXPECT_EQ(destroyed, 20);
    EXPECT_EQ(runs, 10);
}

}  // namespace
}  // namespace sg
