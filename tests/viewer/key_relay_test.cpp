// KeyRelay (apps/viewer/key_relay.hpp): a key tapped between two frames reaches Dear ImGui as
// down for one frame and up the next; keys held across frames pass straight through.
#include <gtest/gtest.h>

#include <vector>

#include <GLFW/glfw3.h>

#include "key_relay.hpp"

namespace {

using sg::viewer::KeyRelay;
using Events = std::vector<KeyRelay::Event>;

KeyRelay::Event press(int key) {
    return {key, 0, GLFW_PRESS, 0};
}
KeyRelay::Event release(int key) {
    return {key, 0, GLFW_RELEASE, 0};
}

TEST(KeyRelay, HoldsBackTheReleaseOfATapUntilAFrameHasSeenThePress) {
    KeyRelay relay;
    EXPECT_EQ(relay.onEvent(press(GLFW_KEY_ESCAPE)), press(GLFW_KEY_ESCAPE));
    EXPECT_EQ(relay.onEvent(release(GLFW_KEY_ESCAPE)), std::nullopt);
    EXPECT_EQ(relay.beginFrame(), Events{}) << "this frame sees Escape down";
    EXPECT_EQ(relay.beginFrame(), Events{release(GLFW_KEY_ESCAPE)}) << "and the next sees it up";
    EXPECT_EQ(relay.beginFrame(), Events{});
}

TEST(KeyRelay, PassesAReleaseAtOnceWhenAFrameSawTheKeyDown) {
    KeyRelay relay;
    EXPECT_EQ(relay.onEvent(press(GLFW_KEY_ENTER)), press(GLFW_KEY_ENTER));
    EXPECT_EQ(relay.beginFrame(), Events{});
    EXPECT_EQ(relay.onEvent(release(GLFW_KEY_ENTER)), release(GLFW_KEY_ENTER));
    EXPECT_EQ(relay.beginFrame(), Events{});
}

TEST(KeyRelay, APressBeforeTheHeldBackReleaseCancelsIt) {
    KeyRelay relay;
    relay.onEvent(press(GLFW_KEY_A));
    relay.onEvent(release(GLFW_KEY_A));
    EXPECT_EQ(relay.beginFrame(), Events{});
    EXPECT_EQ(relay.onEvent(press(GLFW_KEY_A)), press(GLFW_KEY_A)) << "A again, held this time";
    EXPECT_EQ(relay.beginFrame(), Events{}) << "the first tap's release must not lift it";
    EXPECT_EQ(relay.beginFrame(), Events{});
    EXPECT_EQ(relay.onEvent(release(GLFW_KEY_A)), release(GLFW_KEY_A));
}

TEST(KeyRelay, ATapTwiceBetweenFramesEndsUpOnce) {
    KeyRelay relay;
    relay.onEvent(press(GLFW_KEY_B));
    relay.onEvent(release(GLFW_KEY_B));
    relay.onEvent(press(GLFW_KEY_B));
    EXPECT_EQ(relay.onEvent(release(GLFW_KEY_B)), std::nullopt);
    EXPECT_EQ(relay.beginFrame(), Events{});
    EXPECT_EQ(relay.beginFrame(), Events{release(GLFW_KEY_B)});
}

TEST(KeyRelay, ReleasesSeveralTappedKeysInTheirOrder) {
    KeyRelay relay;
    for (int key : {GLFW_KEY_P, GLFW_KEY_H, GLFW_KEY_BACKSPACE}) {
        relay.onEvent(press(key));
        relay.onEvent(release(key));
    }
    EXPECT_EQ(relay.beginFrame(), Events{});
    EXPECT_EQ(relay.beginFrame(),
              (Events{release(GLFW_KEY_P), release(GLFW_KEY_H), release(GLFW_KEY_BACKSPACE)}));
}

TEST(KeyRelay, RepeatsPassThrough) {
    KeyRelay relay;
    relay.onEvent(press(GLFW_KEY_BACKSPACE));
    const KeyRelay::Event repeat{GLFW_KEY_BACKSPACE, 0, GLFW_REPEAT, 0};
    EXPECT_EQ(relay.onEvent(repeat), repeat);
}

}  // namespace
