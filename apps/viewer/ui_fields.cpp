#include "ui_fields.hpp"

#include <algorithm>

#include <imgui.h>

namespace sg::viewer {

namespace {

// The entry being typed, from its last change to its commit. Only one field has the keyboard
// at a time, so one is enough.
struct TypedEntry {
    ImGuiID id = 0;  // 0: none
    float values[4] = {};
};

TypedEntry& typedEntry() {
    static TypedEntry entry;
    return entry;
}

bool dragField(const char* label, float* values, int count, float speed, float min, float max,
               const char* format) {
    switch (count) {
        case 1:
            return ImGui::DragFloat(label, values, speed, min, max, format);
        case 2:
            return ImGui::DragFloat2(label, values, speed, min, max, format);
        case 3:
            return ImGui::DragFloat3(label, values, speed, min, max, format);
        default:
            return ImGui::DragFloat4(label, values, speed, min, max, format);
    }
}

// Whether `edited`, what the widget `id` (the last item) left in its copy of `values` this
// frame, applies now; writes it to `values` when it does.
bool applyLiveOrOnCommit(ImGuiID id, float* values, const float* edited, int count, bool changed) {
    // A drag holds the left button and no text cursor; a typed entry has the text cursor (and
    // the button is up, or down only to place that cursor).
    const bool dragging = ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
                          !ImGui::GetIO().WantTextInput;
    TypedEntry& typed = typedEntry();
    if (changed && dragging) {
        std::copy_n(edited, count, values);
        return true;
    }
    if (changed) {
        typed.id = id;
        std::copy_n(edited, count, typed.values);
    }
    if (ImGui::IsItemDeactivatedAfterEdit() && typed.id == id) {
        typed.id = 0;
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false))
            return false;  // dropped: ImGui has put the text back as it was
        std::copy_n(typed.values, count, values);
        return true;
    }
    return false;
}

}  // namespace

bool dragFloats(const char* label, float* values, int count, float speed, float min, float max,
                const char* format) {
    count = std::clamp(count, 1, 4);
    const ImGuiID id = ImGui::GetID(label);
    float edited[4] = {};
    std::copy_n(values, count, edited);
    const bool changed = dragField(label, edited, count, speed, min, max, format);
    return applyLiveOrOnCommit(id, values, edited, count, changed);
}

bool colourEdit3(const char* label, float* rgb) {
    const ImGuiID id = ImGui::GetID(label);
    float edited[3] = {rgb[0], rgb[1], rgb[2]};
    const bool changed = ImGui::ColorEdit3(label, edited);
    return applyLiveOrOnCommit(id, rgb, edited, 3, changed);
}

bool clickedOnEmptyContent() {
    if (!ImGui::IsWindowHovered() || !ImGui::IsMouseClicked(ImGuiMouseButton_Left) ||
        ImGui::IsAnyItemHovered()) {
        return false;
    }
    // The content region as it shows: ImGui gives it in the scrolled content's coordinates.
    const ImVec2 origin = ImGui::GetWindowPos();
    const ImVec2 scroll(ImGui::GetScrollX(), ImGui::GetScrollY());
    const ImVec2 min = ImGui::GetWindowContentRegionMin(), max = ImGui::GetWindowContentRegionMax();
    const ImVec2 mouse = ImGui::GetMousePos();
    const float left = origin.x + min.x + scroll.x, top = origin.y + min.y + scroll.y;
    const float right = origin.x + max.x + scroll.x, bottom = origin.y + max.y + scroll.y;
    return mouse.x >= left && mouse.x < right && mouse.y >= top && mouse.y < bottom;
}

}  // namespace sg::viewer
