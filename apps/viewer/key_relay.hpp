// apps/viewer/key_relay.hpp: hands the window's key events to Dear ImGui so that no tap is lost.
//
// Dear ImGui 1.86 (Debian 12's) reads keys as held or not once a frame (io.KeysDown), so a key
// pressed and released between two frames never reaches it: an Escape or Enter typed into a
// field at a low frame rate (or by a tool such as xdotool) was lost, and the field kept the
// keyboard, so every viewer key after it went to the field too. The relay holds back a release
// that comes before ImGui has seen its press in a frame, and hands it over at the start of the
// frame after: ImGui then sees the key down for one frame. The viewer's own key handling is not
// delayed; only what ImGui sees is.
//
// Use: every GLFW key event through onEvent() (it says what ImGui should get now), and
// beginFrame() just before ImGui::NewFrame() (the releases held back that are due now).
#pragma once

#include <optional>
#include <vector>

namespace sg::viewer {

class KeyRelay {
  public:
    struct Event {
        int key = 0, scancode = 0, action = 0, mods = 0;  // GLFW's codes
        bool operator==(const Event&) const = default;
    };

    // The event for ImGui now, or nothing when it is a release held back.
    std::optional<Event> onEvent(const Event& event);
    // The releases ImGui should get before this frame's NewFrame.
    std::vector<Event> beginFrame();

  private:
    std::vector<int> pressedSinceFrame_;  // keys pressed since the last beginFrame()
    std::vector<Event> heldBack_;         // releases of those keys
    std::vector<Event> due_;              // releases whose press a NewFrame has seen
};

}  // namespace sg::viewer
