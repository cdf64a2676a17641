// apps/viewer/key_bindings.hpp: which key does what in sgview, in one table.
//
// Keys reach the viewer as sg::Key, whether they come from the window (keyFromGlfw) or from an
// input script, so both are routed by the same table: a key bound to a viewer command runs the
// command when it goes down; every other key goes to the scene's sg::Input, where the lecture's
// behaviours read W/S/A/D/L/R and Space. The help overlay and docs/viewer.md list these tables.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "sg/behaviours/input.hpp"

namespace sg::viewer {

enum class ViewerCommand : std::uint8_t {
    TogglePause,
    SingleStep,
    Slower,
    Faster,
    ResetScene,
    FrameSelection,
    ToggleGrid,
    ToggleWireframe,
    Screenshot,
    ToggleHelp,
    OpenLecture1,  // keys 1-4: the lecture's scenes, kLectureScenes order
    OpenLecture2,
    OpenLecture3,
    OpenLecture4,
};

struct KeyBinding {
    Key key;
    ViewerCommand command;
    std::string_view keyLabel;     // as the help shows it: "Period", "F12"
    std::string_view description;  // what it does
};

// Every viewer key, in the order the help lists them. Two keys may share a command (H, F1).
std::span<const KeyBinding> viewerKeyBindings();
std::optional<ViewerCommand> viewerCommandFor(Key key);
// The lecture scene a command opens (0..3), or nullopt for the other commands.
std::optional<int> lectureSceneIndex(ViewerCommand command);

// The keys the lecture's behaviours read, for the help (they are not bound to commands).
struct HelpRow {
    std::string_view keys;
    std::string_view description;
};
std::span<const HelpRow> sceneKeyHelp();
std::span<const HelpRow> mouseHelp();

// The sg::Key for a GLFW key code (GLFW_KEY_*), nullopt for keys sg::Key does not have.
std::optional<Key> keyFromGlfw(int glfwKey);

}  // namespace sg::viewer
