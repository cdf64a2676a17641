// The viewer's clock: fixed steps land where simulate() lands, pause, single step and speed.
#include <gtest/gtest.h>

#include "time_control.hpp"

namespace sg::viewer {
namespace {

TEST(TimeControl, FixedStepsAreMultipliedNotAdded) {
    TimeControl clock(0.1);
    double t = 0.0;
    for (int k = 1; k <= 30; ++k) {
        t = *clock.nextTime(t, 123.0);  // the real frame time does not matter
        EXPECT_EQ(t, double(k) * 0.1) << k;
    }
}

TEST(TimeControl, RealTimeIsScaledAndCapped) {
    TimeControl clock;
    EXPECT_DOUBLE_EQ(*clock.nextTime(1.0, 0.02), 1.02);
    clock.faster();
    EXPECT_DOUBLE_EQ(clock.speed(), 2.0);
    EXPECT_DOUBLE_EQ(*clock.nextTime(1.0, 0.02), 1.04);
    EXPECT_DOUBLE_EQ(*clock.nextTime(0.0, 5.0), 2.0 * TimeControl::kMaxFrameSeconds);
}

TEST(TimeControl, PauseAndStep) {
    TimeControl clock(0.25);
    EXPECT_EQ(*clock.nextTime(0.0, 0.0), 0.25);
    clock.togglePause();
    EXPECT_TRUE(clock.paused());
    EXPECT_FALSE(clock.nextTime(0.25, 0.0));
    clock.requestStep();
    EXPECT_EQ(*clock.nextTime(0.25, 0.0), 0.5);
    EXPECT_FALSE(clock.nextTime(0.5, 0.0));  // one step only, still paused
    clock.togglePause();
    EXPECT_EQ(*clock.nextTime(0.5, 0.0), 0.75);  // counting on from where it stood
}

TEST(TimeControl, StepPausesAPlayingClock) {
    TimeControl clock;
    clock.requestStep();
    EXPECT_TRUE(clock.paused());
    EXPECT_DOUBLE_EQ(*clock.nextTime(2.0, 1.0), 2.0 + TimeControl::kDefaultStep);
}

TEST(TimeControl, SpeedsStopAtTheEnds) {
    TimeControl clock;
    for (int i = 0; i < 20; ++i)
        clock.slower();
    EXPECT_DOUBLE_EQ(clock.speed(), TimeControl::kSpeeds.front());
    for (int i = 0; i < 20; ++i)
        clock.faster();
    EXPECT_DOUBLE_EQ(clock.speed(), TimeControl::kSpeeds.back());
    clock.setSpeed(0.3);
    EXPECT_DOUBLE_EQ(clock.speed(), 0.25);
}

TEST(TimeControl, ASpeedChangeRebasesTheFixedSteps) {
    TimeControl clock(0.5);
    double t = *clock.nextTime(0.0, 0.0);  // 0.5
    clock.faster();
    t = *clock.nextTime(t, 0.0);
    EXPECT_EQ(t, 1.5);
    clock.restart(10.0);
    EXPECT_EQ(*clock.nextTime(10.0, 0.0), 11.0);
}

}  // namespace
}  // namespace sg::viewer
