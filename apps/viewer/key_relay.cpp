#include "key_relay.hpp"

#include <algorithm>

#define GLFW_INCLUDE_NONE  // the action codes only
#include <GLFW/glfw3.h>

namespace sg::viewer {

namespace {

// Removes the release of `key` from `events`; true if there was one.
bool dropRelease(std::vector<KeyRelay::Event>& events, int key) {
    const auto end = std::remove_if(events.begin(), events.end(),
                                    [&](const KeyRelay::Event& e) { return e.key == key; });
    const bool found = end != events.end();
    events.erase(end, events.end());
    return found;
}

}  // namespace

std::optional<KeyRelay::Event> KeyRelay::onEvent(const Event& event) {
    if (event.action == GLFW_PRESS) {
        // Pressed again before a held-back release went out: the key is down again, so that
        // release must not go out later and lift it.
        dropRelease(heldBack_, event.key);
        dropRelease(due_, event.key);
        pressedSinceFrame_.push_back(event.key);
        return event;
    }
    if (event.action == GLFW_RELEASE &&
        std::find(pressedSinceFrame_.begin(), pressedSinceFrame_.end(), event.key) !=
            pressedSinceFrame_.end()) {
        heldBack_.push_back(event);
        return std::nullopt;
    }
    return event;  // a release of a key ImGui has seen down, or a repeat
}

std::vector<KeyRelay::Event> KeyRelay::beginFrame() {
    std::vector<Event> now = std::move(due_);
    due_ = std::move(heldBack_);
    heldBack_.clear();
    pressedSinceFrame_.clear();
    return now;
}

}  // namespace sg::viewer
