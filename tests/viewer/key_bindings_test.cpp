// The key table: the issue's keys are bound, the lecture's scene keys are not, GLFW codes map.
#include <gtest/gtest.h>

#include <set>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "key_bindings.hpp"

namespace sg::viewer {
namespace {

TEST(KeyBindings, TheViewerKeysOfTheIssue) {
    const struct {
        Key key;
        ViewerCommand command;
    } expected[] = {
        {Key::P, ViewerCommand::TogglePause},      {Key::Period, ViewerCommand::SingleStep},
        {Key::LeftBracket, ViewerCommand::Slower}, {Key::RightBracket, ViewerCommand::Faster},
        {Key::Home, ViewerCommand::ResetScene},    {Key::F, ViewerCommand::FrameSelection},
        {Key::G, ViewerCommand::ToggleGrid},       {Key::Z, ViewerCommand::ToggleWireframe},
        {Key::F12, ViewerCommand::Screenshot},     {Key::H, ViewerCommand::ToggleHelp},
        {Key::F1, ViewerCommand::ToggleHelp},      {Key::Digit1, ViewerCommand::OpenLecture1},
        {Key::Digit4, ViewerCommand::OpenLecture4}};
    for (const auto& e : expected)
        EXPECT_EQ(viewerCommandFor(e.key), e.command) << keyName(e.key);
}

TEST(KeyBindings, SceneKeysReachTheScene) {
    for (Key key : {Key::W, Key::S, Key::A, Key::D, Key::L, Key::R, Key::Space})
        EXPECT_FALSE(viewerCommandFor(key)) << keyName(key);
}

TEST(KeyBindings, EveryKeyBoundOnceAndDescribed) {
    std::set<Key> seen;
    for (const KeyBinding& binding : viewerKeyBindings()) {
        EXPECT_TRUE(seen.insert(binding.key).second) << keyName(binding.key);
        EXPECT_FALSE(binding.keyLabel.empty());
        EXPECT_FALSE(binding.description.empty());
    }
    EXPECT_EQ(sceneKeyHelp().size(), 5u);
    EXPECT_FALSE(mouseHelp().empty());
}

TEST(KeyBindings, LectureScenes) {
    EXPECT_EQ(lectureSceneIndex(ViewerCommand::OpenLecture1), 0);
    EXPECT_EQ(lectureSceneIndex(ViewerCommand::OpenLecture3), 2);
    EXPECT_FALSE(lectureSceneIndex(ViewerCommand::TogglePause));
}

TEST(KeyBindings, GlfwCodes) {
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_W), Key::W);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_A), Key::A);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_Z), Key::Z);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_3), Key::Digit3);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_KP_3), Key::Digit3);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_F1), Key::F1);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_F12), Key::F12);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_SPACE), Key::Space);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_PERIOD), Key::Period);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_LEFT_BRACKET), Key::LeftBracket);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_RIGHT_BRACKET), Key::RightBracket);
    EXPECT_EQ(keyFromGlfw(GLFW_KEY_HOME), Key::Home);
    EXPECT_FALSE(keyFromGlfw(GLFW_KEY_LEFT_SHIFT));
    EXPECT_FALSE(keyFromGlfw(GLFW_KEY_UNKNOWN));
}

}  // namespace
}  // namespace sg::viewer
