// apps/viewer/ui_fields.hpp: Dear ImGui helpers the panels share, where ImGui's own widgets do
// not quite do what the viewer needs.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sg::viewer {

// DragFloat (count 1) to DragFloat4 (count 4) over `values`, saying when to apply them: while
// the mouse drags the field, live, every frame it changes; a number typed into it (after a
// Ctrl+click or double-click) only when the entry is committed (Enter, Tab, or a click
// elsewhere), with the typed numbers in `values`; Escape drops the entry. ImGui itself writes a
// typed number on every keystroke, so typing 1e39 would apply 1 and 1000 before the 1e39 that
// the engine refuses, and the refusal would leave 1000. `min` and `max` limit dragging only, as
// ImGui's do. `boxLabels`, if given (one a box), show in the boxes before their numbers ("Z
// 90.00"), for fields whose order is not (x, y, z); a typed entry is the number alone. Returns
// true when `values` should be applied now.
bool dragFloats(const char* label, float* values, int count, float speed, float min, float max,
                const char* format, std::span<const std::string> boxLabels = {});

// Every box shows its number whole: in a box too narrow for the format's decimals it has fewer
// (rounded, not cut off), and a number that rounds to zero shows as 0, never -0.000. A box the
// user leaves alone keeps its exact value when another is edited.
//
// ImGui::ColorEdit3 over `rgb`, applied as dragFloats applies: live while the mouse drags a
// channel or the picker, a typed channel or hex code only when committed (typing 200 would
// otherwise apply 2 and 20 first). A channel typed outside 0..255 is clamped into it (300 is 255,
// -5 is 0); the boxes take digits and signs only (Dear ImGui drops an 'e' as it is typed, so
// "1e39" reads 139 in the box before it is committed). Returns true when `rgb` should be applied
// now.
bool colourEdit3(const char* label, float* rgb);

// ImGui::SliderFloat over `value`, applied as dragFloats applies: live while the mouse drags it,
// a typed number (Ctrl+click) only when committed. The Time slider scrubbed at every keystroke:
// typing 1e39 ran the scene to 1 s, then 1000 s, before the refusal.
bool sliderFloat(const char* label, float* value, float min, float max, const char* format);

// ImGui::InputText over `text`, of any length: true when Enter is pressed in it, with what it
// holds then in `text`. (A fixed buffer cut a node path of 256 bytes or more, a deep glTF
// bone's, so that Enter on it unchanged looked up another path.)
bool enteredText(const char* label, std::string& text);

// After a line of text that may be cut off at the panel's edge (a long node path or message):
// while the mouse is over it, the whole of `text`, wrapped, in a tooltip.
void wholeTextOnHover(const std::string& text);

// `text` cut into lines `width` pixels wide (the last may be narrower) at spaces only, each line
// as many words as fit (a word wider than `width` alone on its line), the spaces at a cut left
// out. ImGui's own wrapping also cuts after a '.' or ',', which split "0.707" into "0." and
// "707" on two lines.
std::vector<std::string_view> linesCutAtSpaces(std::string_view text, float width);
// The text of ImGui::TextDisabled, wrapped at the panel's edge by linesCutAtSpaces().
void textDisabledCutAtSpaces(std::string_view text);

// SameLine() when an item `width` wide still fits beside the last one in the panel; otherwise
// the next item starts a new line, rather than be cut off at the panel's edge (a narrow window).
void sameLineIfFits(float width);
// The widths of ImGui::Button and ImGui::RadioButton with this label, for sameLineIfFits().
float buttonWidth(const char* label);
float radioButtonWidth(const char* label);

// True when the left button went down this frame on empty space inside the current window's
// content: not on an item, nor the title bar, the scroll bars or the window's edges (which move,
// collapse and resize the window).
bool clickedOnEmptyContent();

}  // namespace sg::viewer
