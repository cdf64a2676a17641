// The timings --stats prints: mean, max and percentiles over the run.
#include <gtest/gtest.h>

#include "frame_stats.hpp"

namespace sg::viewer {
namespace {

TEST(RunningStats, MeanMaxAndPercentiles) {
    RunningStats stats;
    EXPECT_EQ(stats.percentile(0.5), 0.0);
    for (int i = 1; i <= 100; ++i)
        stats.add(double(i));
    EXPECT_EQ(stats.count(), 100u);
    EXPECT_DOUBLE_EQ(stats.mean(), 50.5);
    EXPECT_EQ(stats.max(), 100.0);
    EXPECT_EQ(stats.last(), 100.0);
    EXPECT_EQ(stats.percentile(0.0), 1.0);
    EXPECT_EQ(stats.percentile(0.5), 51.0);  // nearest rank of 49.5: the 51st value
    EXPECT_EQ(stats.percentile(0.95), 95.0);
    EXPECT_EQ(stats.percentile(1.0), 100.0);
    EXPECT_GT(stats.smoothed(), 60.0);  // recent values weigh most
}

}  // namespace
}  // namespace sg::viewer
