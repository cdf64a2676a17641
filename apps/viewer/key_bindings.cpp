#include "key_bindings.hpp"

#include <array>

#define GLFW_INCLUDE_NONE  // the key codes only: no GL header, no link dependency
#include <GLFW/glfw3.h>

namespace sg::viewer {
namespace {

using C = ViewerCommand;

constexpr std::array kBindings = {
    KeyBinding{Key::P, C::TogglePause, "P", "pause / play"},
    KeyBinding{Key::Period, C::SingleStep, "Period (.)", "advance one frame (pauses)"},
    KeyBinding{Key::LeftBracket, C::Slower, "[", "half the speed"},
    KeyBinding{Key::RightBracket, C::Faster, "]", "double the speed"},
    KeyBinding{Key::Home, C::ResetScene, "Home", "reset: reload the scene from its file"},
    KeyBinding{Key::F, C::FrameSelection, "F", "frame the selection (orbit camera)"},
    KeyBinding{Key::G, C::ToggleGrid, "G", "grid and axes"},
    KeyBinding{Key::Z, C::ToggleWireframe, "Z", "wireframe"},
    KeyBinding{Key::F12, C::Screenshot, "F12", "screenshot to a PNG (path shown)"},
    KeyBinding{Key::H, C::ToggleHelp, "H", "this help"},
    KeyBinding{Key::F1, C::ToggleHelp, "F1", "this help"},
    KeyBinding{Key::Digit1, C::OpenLecture1, "1", "open simple_transform.json"},
    KeyBinding{Key::Digit2, C::OpenLecture2, "2", "open simple_car.json"},
    KeyBinding{Key::Digit3, C::OpenLecture3, "3", "open simple_solar.json"},
    KeyBinding{Key::Digit4, C::OpenLecture4, "4", "open simple_cube3d.json"},
};

constexpr std::array kSceneKeys = {
    HelpRow{"W / S", "Mover: forward / back along its +Z"},
    HelpRow{"A / D", "Mover: turn left / right"},
    HelpRow{"L", "Mover: look at the main camera"},
    HelpRow{"R", "Mover: start / stop circling the main camera"},
    HelpRow{"Space", "toggle Spinners and RotateFromTo"},
};

constexpr std::array kMouse = {
    HelpRow{"left drag", "orbit (switches to the orbit camera)"},
    HelpRow{"right / middle drag", "pan"},
    HelpRow{"wheel", "zoom"},
    HelpRow{"left click", "select the object under the cursor"},
    HelpRow{"drop a file", "open it (.json, .gltf, .glb)"},
};

struct GlfwKey {
    int code;
    Key key;
};

constexpr std::array kGlfwKeys = {
    GlfwKey{GLFW_KEY_SPACE, Key::Space},
    GlfwKey{GLFW_KEY_ENTER, Key::Enter},
    GlfwKey{GLFW_KEY_KP_ENTER, Key::Enter},
    GlfwKey{GLFW_KEY_ESCAPE, Key::Escape},
    GlfwKey{GLFW_KEY_TAB, Key::Tab},
    GlfwKey{GLFW_KEY_BACKSPACE, Key::Backspace},
    GlfwKey{GLFW_KEY_UP, Key::Up},
    GlfwKey{GLFW_KEY_DOWN, Key::Down},
    GlfwKey{GLFW_KEY_LEFT, Key::Left},
    GlfwKey{GLFW_KEY_RIGHT, Key::Right},
    GlfwKey{GLFW_KEY_HOME, Key::Home},
    GlfwKey{GLFW_KEY_END, Key::End},
    GlfwKey{GLFW_KEY_PAGE_UP, Key::PageUp},
    GlfwKey{GLFW_KEY_PAGE_DOWN, Key::PageDown},
    GlfwKey{GLFW_KEY_PERIOD, Key::Period},
    GlfwKey{GLFW_KEY_KP_DECIMAL, Key::Period},
    GlfwKey{GLFW_KEY_COMMA, Key::Comma},
    GlfwKey{GLFW_KEY_MINUS, Key::Minus},
    GlfwKey{GLFW_KEY_EQUAL, Key::Equal},
    GlfwKey{GLFW_KEY_LEFT_BRACKET, Key::LeftBracket},
    GlfwKey{GLFW_KEY_RIGHT_BRACKET, Key::RightBracket},
    GlfwKey{GLFW_KEY_SLASH, Key::Slash},
};

}  // namespace

std::span<const KeyBinding> viewerKeyBindings() {
    return kBindings;
}

std::optional<ViewerCommand> viewerCommandFor(Key key) {
    for (const KeyBinding& binding : kBindings) {
        if (binding.key == key)
            return binding.command;
    }
    return std::nullopt;
}

std::optional<int> lectureSceneIndex(ViewerCommand command) {
    switch (command) {
        case C::OpenLecture1:
            return 0;
        case C::OpenLecture2:
            return 1;
        case C::OpenLecture3:
            return 2;
        case C::OpenLecture4:
            return 3;
        default:
            return std::nullopt;
    }
}

std::span<const HelpRow> sceneKeyHelp() {
    return kSceneKeys;
}

std::span<const HelpRow> mouseHelp() {
    return kMouse;
}

// Letters, digits and F-keys are contiguous in both tables.
static_assert(int(Key::Z) - int(Key::A) == GLFW_KEY_Z - GLFW_KEY_A);
static_assert(int(Key::Digit9) - int(Key::Digit0) == GLFW_KEY_9 - GLFW_KEY_0);
static_assert(int(Key::F12) - int(Key::F1) == GLFW_KEY_F12 - GLFW_KEY_F1);

std::optional<Key> keyFromGlfw(int glfwKey) {
    if (glfwKey >= GLFW_KEY_A && glfwKey <= GLFW_KEY_Z)
        return Key(int(Key::A) + (glfwKey - GLFW_KEY_A));
    if (glfwKey >= GLFW_KEY_0 && glfwKey <= GLFW_KEY_9)
        return Key(int(Key::Digit0) + (glfwKey - GLFW_KEY_0));
    if (glfwKey >= GLFW_KEY_KP_0 && glfwKey <= GLFW_KEY_KP_9)
        return Key(int(Key::Digit0) + (glfwKey - GLFW_KEY_KP_0));
    if (glfwKey >= GLFW_KEY_F1 && glfwKey <= GLFW_KEY_F12)
        return Key(int(Key::F1) + (glfwKey - GLFW_KEY_F1));
    for (const GlfwKey& entry : kGlfwKeys) {
        if (entry.code == glfwKey)
            return entry.key;
    }
    return std::nullopt;
}

}  // namespace sg::viewer
