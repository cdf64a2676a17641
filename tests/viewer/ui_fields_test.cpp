// ui_fields.hpp through Dear ImGui itself, without a window: a context with the default font,
// fed mouse and keys frame by frame as the GLFW back end would feed them. A number typed into a
// drag field or a colour edit's channel applies once, when committed, never keystroke by
// keystroke; Escape drops it; a drag still applies live. A click on a panel's empty content is told
// from one on its title bar.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <imgui.h>

#include "ui_fields.hpp"

namespace sg::viewer {
namespace {

constexpr int kEnterKey = 300, kEscapeKey = 301, kEndKey = 302;  // io.KeysDown's "native" codes

class HeadlessImGui {
  public:
    HeadlessImGui() : context_(ImGui::CreateContext()) {
        ImGuiIO& io = ImGui::GetIO();
        io.IniFilename = nullptr;
        io.DisplaySize = ImVec2(640.0f, 480.0f);
        io.DeltaTime = 1.0f / 60.0f;
        io.KeyMap[ImGuiKey_Enter] = kEnterKey;
        io.KeyMap[ImGuiKey_Escape] = kEscapeKey;
        io.KeyMap[ImGuiKey_End] = kEndKey;
        unsigned char* pixels = nullptr;
        int width = 0, height = 0;
        io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
        io.MousePos = ImVec2(630.0f, 470.0f);  // off the window
    }
    ~HeadlessImGui() { ImGui::DestroyContext(context_); }
    HeadlessImGui(const HeadlessImGui&) = delete;
    HeadlessImGui& operator=(const HeadlessImGui&) = delete;

    // One frame of a 400x300 window at the origin with draw() in it.
    template <typename F>
    void frame(F&& draw, int count = 1) {
        for (int i = 0; i < count; ++i) {
            ImGui::NewFrame();
            ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f));
            ImGui::SetNextWindowSize(ImVec2(400.0f, 300.0f));
            ImGui::Begin("Panel", nullptr, ImGuiWindowFlags_NoSavedSettings);
            draw();
            ImGui::End();
            ImGui::Render();
        }
    }

    ImGuiIO& io() { return ImGui::GetIO(); }

  private:
    ImGuiContext* context_;
};

// A field over `value`, as the inspector draws one: what it applies goes to `value` and is
// recorded.
struct Field {
    float value = 0.0f;
    std::vector<float> applied;
    ImVec2 centre;

    void draw() {
        float edited = value;
        if (dragFloats("x", &edited, 1, 0.1f, 0.0f, 0.0f, "%.3f")) {
            applied.push_back(edited);
            value = edited;
        }
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        centre = ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y));
    }
};

// Three boxes labelled as the inspector's Euler angles are; `centre` is that of the third.
struct LabelledField {
    float values[3] = {1.0f, 2.0f, 3.0f};
    std::vector<std::array<float, 3>> applied;
    ImVec2 centre;

    void draw() {
        const std::string labels[3] = {"Z", "X", "Y"};
        const float width = ImGui::CalcItemWidth();
        float edited[3] = {values[0], values[1], values[2]};
        if (dragFloats("Euler ZXY", edited, 3, 0.5f, 0.0f, 0.0f, "%.2f", labels)) {
            applied.push_back({edited[0], edited[1], edited[2]});
            std::copy_n(edited, 3, values);
        }
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        centre = ImVec2(min.x + width * 5.0f / 6.0f, 0.5f * (min.y + max.y));
    }
};

// A colour edit over `rgb`, as the inspector draws one; `centre` is that of its red channel.
struct ColourField {
    float rgb[3] = {0.0f, 0.0f, 0.0f};
    std::vector<float> appliedRed;
    ImVec2 centre;

    void draw() {
        float edited[3] = {rgb[0], rgb[1], rgb[2]};
        if (colourEdit3("colour", edited)) {
            appliedRed.push_back(edited[0]);
            std::copy_n(edited, 3, rgb);
        }
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        centre = ImVec2(min.x + 8.0f, 0.5f * (min.y + max.y));
    }
};

// A text field over `source`, redrawn from it every frame as the inspector's node references
// are: what Enter gives is recorded.
struct TextField {
    std::string source;
    std::vector<std::string> entered;
    ImVec2 centre;

    void draw() {
        std::string text = source;
        if (enteredText("path", text))
            entered.push_back(text);
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        centre = ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y));
    }
};

// Ctrl+click on the field (text entry), then `text` typed a character a frame.
// A click on the field (a ctrl-click turns a number drag into text input).
template <typename AnyField>
void clickInto(HeadlessImGui& ui, AnyField& field, bool ctrl) {
    const auto draw = [&] { field.draw(); };
    ui.frame(draw);
    ui.io().MousePos = field.centre;
    ui.frame(draw, 2);
    ui.io().KeyCtrl = ctrl;
    ui.io().MouseDown[0] = true;
    ui.frame(draw);
    ui.io().MouseDown[0] = false;
    ui.io().KeyCtrl = false;
    ui.frame(draw, 2);
}

template <typename AnyField>
void typeInto(HeadlessImGui& ui, AnyField& field, const char* text) {
    const auto draw = [&] { field.draw(); };
    clickInto(ui, field, true);
    for (const char* c = text; *c != '\0'; ++c) {
        ui.io().AddInputCharacter(static_cast<unsigned>(*c));
        ui.frame(draw);
    }
}

template <typename AnyField>
void press(HeadlessImGui& ui, AnyField& field, int key) {
    const auto draw = [&] { field.draw(); };
    ui.io().KeysDown[key] = true;
    ui.frame(draw);
    ui.io().KeysDown[key] = false;
    ui.frame(draw, 2);
}

TEST(UiFields, ATypedNumberAppliesOnceWhenCommitted) {
    HeadlessImGui ui;
    Field field;
    typeInto(ui, field, "1e39");
    EXPECT_TRUE(field.applied.empty()) << "applied " << field.applied.front() << " while typing";
    EXPECT_EQ(field.value, 0.0f);
    press(ui, field, kEnterKey);
    ASSERT_EQ(field.applied.size(), 1u);
    EXPECT_GT(field.applied[0], 1e38f);  // 1e39 is beyond float: the engine refuses it whole
    field.applied.clear();
    typeInto(ui, field, "25");
    press(ui, field, kEnterKey);
    EXPECT_EQ(field.applied, std::vector<float>{25.0f});
}

// The Time slider, typed into: 1 and 10 were scrubbed to on the way to 100.
struct SliderField {
    float value = 0.0f;
    std::vector<float> applied;
    ImVec2 centre;

    void draw() {
        float edited = value;
        if (sliderFloat("##time", &edited, 0.0f, 10.0f, "t = %.3f s")) {
            applied.push_back(edited);
            value = edited;
        }
        const ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
        centre = ImVec2(0.5f * (min.x + max.x), 0.5f * (min.y + max.y));
    }
};

TEST(UiFields, ATypedSliderValueAppliesOnceWhenCommitted) {
    HeadlessImGui ui;
    SliderField field;
    typeInto(ui, field, "100");
    EXPECT_TRUE(field.applied.empty()) << "applied " << field.applied.front() << " while typing";
    press(ui, field, kEnterKey);
    EXPECT_EQ(field.applied, std::vector<float>{100.0f});
}

// A field and the Time slider in one panel, in either order; `centre` is the field's.
struct FieldAndSlider {
    bool fieldFirst = true;
    Field field;
    SliderField slider;
    ImVec2 centre;

    void draw() {
        if (fieldFirst)
            field.draw();
        slider.draw();
        if (!fieldFirst)
            field.draw();
        centre = field.centre;
    }
};

// Presses the mouse at `at` and moves it 20 pixels right a frame, three times, the button still
// down.
template <typename AnyField>
void dragFrom(HeadlessImGui& ui, AnyField& panel, ImVec2 at) {
    const auto draw = [&] { panel.draw(); };
    ui.io().MousePos = at;
    ui.frame(draw);
    ui.io().MouseDown[0] = true;
    ui.frame(draw);
    for (int i = 0; i < 3; ++i) {
        ui.io().MousePos.x += 20.0f;
        ui.frame(draw);
    }
}

// A number typed into a field and, without Enter, the slider dragged at once: the field's entry
// applies (the click elsewhere commits it) and the slider scrubs live to where the drag ends. The
// slider's first changes read as typed (io.WantTextInput is the last frame's), took the place of
// the field's entry, and on release put the scene back where the drag began.
TEST(UiFields, ADragRightAfterTypingElsewhereScrubsLive) {
    for (const bool fieldFirst : {true, false}) {
        SCOPED_TRACE(fieldFirst ? "the field drawn first" : "the slider drawn first");
        HeadlessImGui ui;
        FieldAndSlider panel;
        panel.fieldFirst = fieldFirst;
        typeInto(ui, panel, "42");
        dragFrom(ui, panel, panel.slider.centre);
        const std::vector<float> live = panel.slider.applied;
        ASSERT_FALSE(live.empty()) << "nothing applied while the button was down";
        ui.io().MouseDown[0] = false;
        ui.frame([&] { panel.draw(); }, 3);
        EXPECT_EQ(panel.field.applied, std::vector<float>{42.0f});
        EXPECT_EQ(panel.slider.applied, live) << "applied on release";
        EXPECT_EQ(panel.slider.value, live.back());
    }
}

// An entry left uncommitted when its field went (its panel closed while typing) does not apply
// on the release of a later drag of the field, which would jump back to the typed number.
TEST(UiFields, AnEntryLeftByAFieldThatWentDoesNotEndItsNextDrag) {
    HeadlessImGui ui;
    Field field;
    typeInto(ui, field, "5");
    ui.frame([] {}, 30);  // half a second: the next press is not a double-click
    ui.frame([&] { field.draw(); });
    dragFrom(ui, field, field.centre);
    ASSERT_FALSE(field.applied.empty()) << "nothing applied while the button was down";
    const std::vector<float> live = field.applied;
    ui.io().MouseDown[0] = false;
    ui.frame([&] { field.draw(); }, 2);
    EXPECT_EQ(field.applied, live) << "applied on release";
}

// A labelled box is one of the field's boxes, under the same rules; what is typed into it is the
// number alone ("3.00", not "Y 3.00"), so that a digit added at its end still reads as a number.
TEST(UiFields, ABoxLabelIsNotPartOfATypedNumber) {
    HeadlessImGui ui;
    LabelledField field;
    typeInto(ui, field, "");
    press(ui, field, kEndKey);
    const auto draw = [&] { field.draw(); };
    ui.io().AddInputCharacter(static_cast<unsigned>('5'));
    ui.frame(draw);
    EXPECT_TRUE(field.applied.empty()) << "applied before the entry was committed";
    press(ui, field, kEnterKey);
    ASSERT_EQ(field.applied.size(), 1u);
    EXPECT_EQ(field.applied[0], (std::array<float, 3>{1.0f, 2.0f, 3.005f}));
}

// A path of 256 bytes or more (a deep glTF bone's) is given back whole: a fixed buffer cut it,
// and Enter on it unchanged looked up a path that is not there, or another node's.
TEST(UiFields, EnterGivesTheWholeTextHoweverLong) {
    HeadlessImGui ui;
    TextField field;
    for (int i = 0; i < 40; ++i)
        field.source += (i > 0 ? "/" : "") + std::string("mixamorig:Bone") + std::to_string(i);
    ASSERT_GT(field.source.size(), 256u);
    clickInto(ui, field, false);
    press(ui, field, kEnterKey);
    EXPECT_EQ(field.entered, std::vector<std::string>{field.source});
}

TEST(UiFields, EscapeDropsATypedNumber) {
    HeadlessImGui ui;
    Field field;
    field.value = 3.0f;
    typeInto(ui, field, "7");
    press(ui, field, kEscapeKey);
    EXPECT_TRUE(field.applied.empty());
    EXPECT_EQ(field.value, 3.0f);
}

TEST(UiFields, ADragAppliesLive) {
    HeadlessImGui ui;
    Field field;
    const auto draw = [&] { field.draw(); };
    ui.frame(draw);
    ui.io().MousePos = field.centre;
    ui.frame(draw, 2);
    ui.io().MouseDown[0] = true;
    ui.frame(draw);
    for (int i = 0; i < 3; ++i) {
        ui.io().MousePos.x += 10.0f;
        ui.frame(draw);
    }
    EXPECT_GE(field.applied.size(), 2u) << "while the button is still down";
    EXPECT_GT(field.value, 0.0f);
    ui.io().MouseDown[0] = false;
    const std::size_t applied = field.applied.size();
    ui.frame(draw, 2);
    EXPECT_EQ(field.applied.size(), applied) << "nothing more on release";
}

TEST(UiFields, ATypedColourChannelAppliesOnceWhenCommitted) {
    HeadlessImGui ui;
    ColourField field;
    typeInto(ui, field, "200");
    EXPECT_TRUE(field.appliedRed.empty())
        << "applied " << field.appliedRed.front() * 255.0f << "/255 while typing";
    EXPECT_EQ(field.rgb[0], 0.0f);
    press(ui, field, kEnterKey);
    ASSERT_EQ(field.appliedRed.size(), 1u);
    EXPECT_FLOAT_EQ(field.appliedRed[0], 200.0f / 255.0f);
    EXPECT_EQ(field.rgb[1], 0.0f) << "only the red channel was typed";
}

// A channel's 0..255 held for dragging only: typed, 300 and -5 reached the mesh as 1.18 and
// -0.02, which no scene file may hold. An 'e' is dropped as it is typed (the box shows 139).
TEST(UiFields, ATypedColourChannelIsClampedTo0To255) {
    const struct {
        const char* typed;
        float red;
    } cases[] = {
        {"300", 1.0f}, {"-5", 0.0f}, {"100000", 1.0f}, {"255", 1.0f}, {"1e39", 139.0f / 255.0f}};
    for (const auto& c : cases) {
        HeadlessImGui ui;
        ColourField field;
        typeInto(ui, field, c.typed);
        press(ui, field, kEnterKey);
        ASSERT_EQ(field.appliedRed.size(), 1u) << c.typed;
        EXPECT_FLOAT_EQ(field.appliedRed[0], c.red) << c.typed;
    }
}

TEST(UiFields, EscapeDropsATypedColourChannel) {
    HeadlessImGui ui;
    ColourField field;
    typeInto(ui, field, "90");
    press(ui, field, kEscapeKey);
    EXPECT_TRUE(field.appliedRed.empty());
    EXPECT_EQ(field.rgb[0], 0.0f);
}

// Clicks at `where` in a panel with a button and many lines of text, scrolled down.
bool clickOnPanel(const ImVec2& where) {
    HeadlessImGui ui;
    bool cleared = false;
    const auto draw = [&] {
        ImGui::Button("button");
        for (int i = 0; i < 100; ++i)
            ImGui::Text("line %d", i);
        if (ImGui::GetFrameCount() < 3)
            ImGui::SetScrollY(200.0f);
        cleared = cleared || clickedOnEmptyContent();
    };
    ui.frame(draw, 3);
    ui.io().MousePos = where;
    ui.frame(draw, 2);
    ui.io().MouseDown[0] = true;
    ui.frame(draw);
    ui.io().MouseDown[0] = false;
    ui.frame(draw);
    return cleared;
}

TEST(UiFields, OnlyAClickOnEmptyContentCounts) {
    EXPECT_TRUE(clickOnPanel(ImVec2(200.0f, 150.0f)));
    EXPECT_FALSE(clickOnPanel(ImVec2(200.0f, 6.0f))) << "the title bar";
    EXPECT_FALSE(clickOnPanel(ImVec2(1.0f, 150.0f))) << "the left edge";
    EXPECT_FALSE(clickOnPanel(ImVec2(396.0f, 150.0f))) << "the scroll bar";
    EXPECT_FALSE(clickOnPanel(ImVec2(500.0f, 150.0f))) << "outside";
}

TEST(UiFields, AClickOnAnItemIsNotOnEmptyContent) {
    HeadlessImGui ui;
    bool cleared = false;
    ImVec2 button;
    const auto draw = [&] {
        ImGui::Button("button");
        button = ImGui::GetItemRectMin();
        cleared = cleared || clickedOnEmptyContent();
    };
    ui.frame(draw);
    ui.io().MousePos = ImVec2(button.x + 5.0f, button.y + 5.0f);
    ui.frame(draw, 2);
    ui.io().MouseDown[0] = true;
    ui.frame(draw);
    ui.io().MouseDown[0] = false;
    ui.frame(draw);
    EXPECT_FALSE(cleared);
}

// The inspector's world rotation in panels of any width: every line is cut at a space, never
// inside a number, and fits, as the text is one line where it fits.
TEST(UiFields, LinesAreCutAtSpacesOnly) {
    HeadlessImGui ui;
    const std::string text = "  quat xyzw (0.123, -0.707, 0.000, 0.707)";
    ui.frame([&] {
        const float whole = ImGui::CalcTextSize(text.c_str()).x;
        EXPECT_EQ(linesCutAtSpaces(text, whole), std::vector<std::string_view>{text});
        for (float width = 60.0f; width < whole; width += 1.0f) {
            SCOPED_TRACE(width);
            std::string joined;
            for (const std::string_view line : linesCutAtSpaces(text, width)) {
                ASSERT_FALSE(line.empty());
                EXPECT_NE(line.back(), ' ');
                EXPECT_NE(line.back(), '.') << line;
                EXPECT_LE(ImGui::CalcTextSize(line.data(), line.data() + line.size()).x, width)
                    << line;
                joined += (joined.empty() ? "" : " ") + std::string(line);
            }
            EXPECT_EQ(joined, text);
        }
    });
    EXPECT_EQ(linesCutAtSpaces("", 100.0f), std::vector<std::string_view>{});
}

// A node path far wider than the 400-pixel panel: over it, a tooltip draws all of it (a quad per
// glyph); elsewhere nothing but the panel is drawn.
TEST(UiFields, TheWholeTextShowsInATooltipOnHover) {
    HeadlessImGui ui;
    std::string path = "Root";
    for (int i = 0; i < 12; ++i)
        path += "/Armature_" + std::to_string(i);
    ImVec2 line;
    const auto draw = [&] {
        ImGui::TextUnformatted(path.c_str());
        line = ImGui::GetItemRectMin();
        wholeTextOnHover(path);
    };
    ui.frame(draw, 2);
    ASSERT_EQ(ImGui::GetDrawData()->CmdListsCount, 1);
    ASSERT_GT(ImGui::CalcTextSize(path.c_str()).x, 400.0f);
    ui.io().MousePos = ImVec2(line.x + 20.0f, line.y + 5.0f);
    ui.frame(draw, 3);
    const ImDrawData* drawn = ImGui::GetDrawData();
    ASSERT_EQ(drawn->CmdListsCount, 2) << "no tooltip";
    const auto glyphs = std::count_if(path.begin(), path.end(), [](char c) { return c != ' '; });
    EXPECT_GE(drawn->CmdLists[1]->VtxBuffer.Size, 4 * glyphs);
}

}  // namespace
}  // namespace sg::viewer
