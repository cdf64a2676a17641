#include "ui_fields.hpp"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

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

// ImGui's DragFloatN, with its own format in each box: the same group of boxes under the same
// IDs, so that it is active, edited and deactivated as one item, as DragFloatN is.
bool dragBoxes(const char* label, float* values, int count, float speed, float min, float max,
               const std::string* formats) {
    const float spacing = ImGui::GetStyle().ItemInnerSpacing.x;
    const float full = ImGui::CalcItemWidth();
    const float one =
        std::max(1.0f, std::floor((full - spacing * float(count - 1)) / float(count)));
    const float last = std::max(1.0f, std::floor(full - (one + spacing) * float(count - 1)));
    bool changed = false;
    ImGui::BeginGroup();
    ImGui::PushID(label);
    for (int i = 0; i < count; ++i) {
        ImGui::PushID(i);
        if (i > 0)
            ImGui::SameLine(0.0f, spacing);
        ImGui::SetNextItemWidth(i + 1 < count ? one : last);
        changed |= ImGui::DragFloat("", &values[i], speed, min, max, formats[i].c_str());
        ImGui::PopID();
    }
    ImGui::PopID();
    const char* shownEnd = std::strstr(label, "##");
    if (shownEnd != label) {
        ImGui::SameLine(0.0f, spacing);
        ImGui::TextUnformatted(label, shownEnd);
    }
    ImGui::EndGroup();
    return changed;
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

// Whether the active item takes typed text this frame: a drag or slider's entry (Ctrl+click,
// double-click) or an InputText (a colour's hex code). Not io.WantTextInput, which is the last
// frame's: a slider grabbed the frame after another field was typed into read as typed, and its
// first changes overwrote that field's entry.
bool activeItemTakesText() {
    const ImGuiContext& g = *ImGui::GetCurrentContext();
    if (g.ActiveId == 0)
        return false;
    if (g.TempInputId == g.ActiveId)
        return true;
    // An InputText of its own (the hex code) claims Home and End while it is active; the claim
    // goes with the next item made active. (ImGui's text state stays with the last item typed
    // into, a drag too once its entry is committed, so it does not tell.)
    return ImGui::IsActiveIdUsingKey(ImGuiKey_Home);
}

// Whether `edited`, what the widget `id` (the last item) left in its copy of `values` this
// frame, applies now; writes it to `values` when it does.
bool applyLiveOrOnCommit(ImGuiID id, float* values, const float* edited, int count, bool changed) {
    // A drag holds the left button and no text cursor; a typed entry has the text cursor (and
    // the button is up, or down only to place that cursor).
    const bool dragging = ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
                          !activeItemTakesText();
    TypedEntry& typed = typedEntry();
    if (dragging) {
        // An entry of this field's own left uncommitted (its panel closed while typing) would
        // otherwise apply on the drag's release, in place of where the drag ended.
        if (typed.id == id)
            typed.id = 0;
        if (!changed)
            return false;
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

// Where the digit of a "%.Nf" format's N is (the viewer's formats have one), or npos.
std::size_t decimalsAt(const std::string& format) {
    const std::size_t at = format.find("%.");
    if (at == std::string::npos || at + 3 >= format.size() ||
        !std::isdigit(static_cast<unsigned char>(format[at + 2])) || format[at + 3] != 'f')
        return std::string::npos;
    return at + 2;
}

// What box `i` shows: its label, if any, then the number.
std::string boxFormat(const std::string& format, std::span<const std::string> boxLabels, int i) {
    return boxLabels.empty() ? format : boxLabels[std::size_t(i)] + " " + format;
}

// `format` with as many of its decimals as let every value fit its box in the next item (a
// DragFloatN of `count` boxes): ImGui cuts off a number wider than its box, so that 0.7071 in a
// narrow panel reads "0.70" and -0.4082 "-0.40", other numbers than the field holds. Rounded to
// fewer decimals it stays the same number.
std::string fittedFormat(const char* format, const float* values, int count,
                         std::span<const std::string> boxLabels) {
    std::string fitted(format);
    const std::size_t digit = decimalsAt(fitted);
    if (digit == std::string::npos)
        return fitted;
    const ImGuiStyle& style = ImGui::GetStyle();
    const float box =
        (ImGui::CalcItemWidth() - style.ItemInnerSpacing.x * float(count - 1)) / float(count) -
        2.0f * style.FramePadding.x;
    char text[64];
    for (char decimals = fitted[digit]; decimals > '0'; --decimals) {
        fitted[digit] = decimals;
        bool fits = true;
        for (int i = 0; i < count && fits; ++i) {
            std::snprintf(text, sizeof text, boxFormat(fitted, boxLabels, i).c_str(),
                          double(values[i]));
            fits = ImGui::CalcTextSize(text).x <= box;
        }
        if (fits)
            return fitted;
    }
    fitted[digit] = '0';
    return fitted;
}

// What a box shows for `value` at this many decimals: a value that rounds to zero shows as 0,
// since "-0.000" (float noise such as -1e-8 from a matrix product) reads as a sign error.
float shownValue(float value, const std::string& format) {
    const std::size_t digit = decimalsAt(format);
    if (digit == std::string::npos)
        return value;
    const float half = 0.5f * std::pow(10.0f, -float(format[digit] - '0'));
    return std::abs(value) < half ? 0.0f : value;
}

}  // namespace

bool dragFloats(const char* label, float* values, int count, float speed, float min, float max,
                const char* format, std::span<const std::string> boxLabels) {
    count = std::clamp(count, 1, 4);
    const ImGuiID id = ImGui::GetID(label);
    // Boxes too narrow for a number such as -88.89 (a narrow inspector, at 800x600) take the
    // whole row, under their label, rather than show 0.7071 as "0.70" or "1". Decided by the
    // width alone, so that a row does not jump while its number is dragged.
    std::string hidden;
    if (count > 1) {
        std::string probe(format);
        if (const std::size_t digit = decimalsAt(probe); digit != std::string::npos)
            probe[digit] = std::min(probe[digit], '2');
        char text[64];
        float widest = 0.0f;
        for (int i = 0; i < (boxLabels.empty() ? 1 : count); ++i) {
            std::snprintf(text, sizeof text, boxFormat(probe, boxLabels, i).c_str(), -88.888888);
            widest = std::max(widest, ImGui::CalcTextSize(text).x);
        }
        const ImGuiStyle& style = ImGui::GetStyle();
        const float box =
            (ImGui::CalcItemWidth() - style.ItemInnerSpacing.x * float(count - 1)) / float(count) -
            2.0f * style.FramePadding.x;
        if (widest > box) {
            ImGui::TextUnformatted(label);
            ImGui::SetNextItemWidth(-FLT_MIN);
            hidden = std::string("##") + label;
            label = hidden.c_str();
        }
    }
    const std::string fitted = fittedFormat(format, values, count, boxLabels);
    float shown[4] = {}, edited[4] = {};
    for (int i = 0; i < count; ++i)
        shown[i] = edited[i] = shownValue(values[i], fitted);
    bool changed = false;
    if (boxLabels.empty()) {
        changed = dragField(label, edited, count, speed, min, max, fitted.c_str());
    } else {
        std::string formats[4];
        for (int i = 0; i < count; ++i)
            formats[i] = boxFormat(fitted, boxLabels, i);
        changed = dragBoxes(label, edited, count, speed, min, max, formats);
    }
    // A box the user left alone keeps its exact value, not the rounded one it showed.
    for (int i = 0; i < count; ++i) {
        if (edited[i] == shown[i])
            edited[i] = values[i];
    }
    return applyLiveOrOnCommit(id, values, edited, count, changed);
}

bool colourEdit3(const char* label, float* rgb) {
    const ImGuiID id = ImGui::GetID(label);
    float edited[3] = {rgb[0], rgb[1], rgb[2]};
    const bool changed = ImGui::ColorEdit3(label, edited);
    // A channel's range limits its drag only: typed, 300 or -5 got through (as 1.18 and -0.02),
    // a colour no scene file may hold (they take 0..1). Clamped, as the box's 0..255 says.
    for (float& channel : edited)
        channel = std::clamp(channel, 0.0f, 1.0f);
    return applyLiveOrOnCommit(id, rgb, edited, 3, changed);
}

bool sliderFloat(const char* label, float* value, float min, float max, const char* format) {
    const ImGuiID id = ImGui::GetID(label);
    float edited = *value;
    const bool changed = ImGui::SliderFloat(label, &edited, min, max, format);
    return applyLiveOrOnCommit(id, value, &edited, 1, changed);
}

bool enteredText(const char* label, std::string& text) {
    return ImGui::InputText(label, &text, ImGuiInputTextFlags_EnterReturnsTrue);
}

void wholeTextOnHover(const std::string& text) {
    if (!ImGui::IsItemHovered() || text.empty())
        return;
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
    ImGui::TextUnformatted(text.c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
}

std::vector<std::string_view> linesCutAtSpaces(std::string_view text, float width) {
    const auto widthOf = [&](std::size_t end) {
        return ImGui::CalcTextSize(text.data(), text.data() + end).x;
    };
    std::vector<std::string_view> lines;
    while (!text.empty()) {
        // The last word end (a space after a non-space) up to which the line fits, else the
        // first one.
        std::size_t cut = text.size();
        if (widthOf(cut) > width) {
            std::size_t fits = std::string_view::npos;
            for (std::size_t i = 1; i < text.size(); ++i) {
                if (text[i] != ' ' || text[i - 1] == ' ')
                    continue;
                if (fits != std::string_view::npos && widthOf(i) > width)
                    break;
                fits = i;
            }
            if (fits != std::string_view::npos)
                cut = fits;
        }
        lines.push_back(text.substr(0, cut));
        text.remove_prefix(cut);
        text.remove_prefix(std::min(text.find_first_not_of(' '), text.size()));
    }
    return lines;
}

void textDisabledCutAtSpaces(std::string_view text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    for (const std::string_view line : linesCutAtSpaces(text, ImGui::GetContentRegionAvail().x))
        ImGui::TextUnformatted(line.data(), line.data() + line.size());
    ImGui::PopStyleColor();
}

void sameLineIfFits(float width) {
    const float right = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + width;
    if (right <= ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x)
        ImGui::SameLine();
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
}

float radioButtonWidth(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x +
           ImGui::CalcTextSize(label, nullptr, true).x;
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
