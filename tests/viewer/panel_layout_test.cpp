// panel_layout.hpp: the panels' default places and the view's rectangle between them, at window
// sizes from 1x1 up and on high-DPI framebuffers; the mouse mapped into the view; and the
// regression it fixes: in simple_transform at the default 1280x720 the demo's magenta cube stood
// behind the inspector and the green one behind the left column.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

#include <imgui.h>

#include "overlay_geometry.hpp"
#include "panel_layout.hpp"
#include "picking.hpp"
#include "viewer_session.hpp"

namespace sg::viewer {
namespace {

// What ImGui's dark style gives at scale 1 with the 13-pixel default font (checked below).
const PanelMetrics kLayoutMetrics{1.0f, 19.0f, 35.0f};

bool layoutOverlaps(const ViewRect& view, const UiRect& panel) {
    const glm::vec2 lo = glm::max(view.pos, panel.pos);
    const glm::vec2 hi = glm::min(view.max(), panel.pos + panel.size);
    return lo.x < hi.x - 1e-3f && lo.y < hi.y - 1e-3f;
}

std::vector<UiRect> layoutPanels(glm::vec2 display, const PanelMetrics& metrics, bool demo) {
    const PanelLayout l = defaultPanelLayout(display, metrics);
    std::vector<UiRect> panels{
        l.hierarchy, l.time,   l.stats,
        l.inspector, l.status, UiRect{{0.0f, 0.0f}, {display.x, metrics.menuHeight}}};  // menu
    if (demo)
        panels.push_back(l.interpolation);
    return panels;
}

TEST(PanelLayout, MetricsAreImGuisFrameAndPaddingBeforeAndInAFrame) {
    ImGuiContext* context = ImGui::CreateContext();
    ImGui::StyleColorsDark();
    ImFontConfig font;  // as ImGuiLayer adds it
    font.SizePixels = 13.0f;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->AddFontDefault(&font);
    const PanelMetrics before = panelMetrics(1.0f);
    EXPECT_FLOAT_EQ(before.menuHeight, kLayoutMetrics.menuHeight);
    EXPECT_FLOAT_EQ(before.statusHeight, kLayoutMetrics.statusHeight);
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280.0f, 720.0f);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
    ImGui::NewFrame();
    const PanelMetrics inFrame = panelMetrics(1.0f);
    EXPECT_FLOAT_EQ(inFrame.menuHeight, ImGui::GetFrameHeight());
    EXPECT_FLOAT_EQ(inFrame.menuHeight, before.menuHeight);
    EXPECT_FLOAT_EQ(inFrame.statusHeight, before.statusHeight);
    ImGui::EndFrame();
    ImGui::DestroyContext(context);
}

TEST(PanelLayout, TheViewIsTheMiddleBetweenThePanelsDefaultPlaces) {
    struct Row {
        ViewSurround surround;
        glm::ivec2 pos, size;
    };
    const Row rows[] = {
        {ViewSurround::None, {0, 0}, {1280, 720}},
        {ViewSurround::Bars, {0, 19}, {1280, 666}},            // 720 - 19 - 35
        {ViewSurround::Panels, {260, 19}, {680, 666}},         // 1280 - 260 - 340
        {ViewSurround::PanelsAndDemo, {260, 19}, {680, 476}},  // 666 - 190
    };
    for (const Row& row : rows) {
        const ViewRect v = viewRect({1280, 720}, {1280, 720}, kLayoutMetrics, row.surround);
        EXPECT_EQ(v.pixelPos, row.pos) << int(row.surround);
        EXPECT_EQ(v.pixelSize, row.size) << int(row.surround);
        EXPECT_EQ(v.pos, glm::vec2(row.pos));
        EXPECT_EQ(v.size, glm::vec2(row.size));
        EXPECT_FLOAT_EQ(v.aspect(), float(row.size.x) / float(row.size.y));
    }
    // GL counts rows from the bottom: above the status bar and the demo.
    const ViewRect v =
        viewRect({1280, 720}, {1280, 720}, kLayoutMetrics, ViewSurround::PanelsAndDemo);
    EXPECT_EQ(v.glBottom(720), 35 + 190);
}

TEST(PanelLayout, TheViewMeetsNoPanelAndFillsTheGapAtUsualSizes) {
    for (const glm::vec2 display :
         {glm::vec2(1280, 720), glm::vec2(1920, 1080), glm::vec2(800, 600), glm::vec2(640, 480),
          glm::vec2(3000, 400)}) {
        for (const bool demo : {false, true}) {
            const ViewSurround surround = demo ? ViewSurround::PanelsAndDemo : ViewSurround::Panels;
            const ViewRect v = viewRect(display, glm::ivec2(display), kLayoutMetrics, surround);
            for (const UiRect& panel : layoutPanels(display, kLayoutMetrics, demo))
                EXPECT_FALSE(layoutOverlaps(v, panel)) << display.x << "x" << display.y;
            const PanelLayout l = defaultPanelLayout(display, kLayoutMetrics);
            // Edges on the panels' own, within a pixel.
            EXPECT_NEAR(v.pos.x, l.hierarchy.size.x, 1.0f);
            EXPECT_NEAR(v.max().x, l.inspector.pos.x, 1.0f);
            EXPECT_NEAR(v.pos.y, kLayoutMetrics.menuHeight, 1.0f);
            EXPECT_NEAR(v.max().y, demo ? l.interpolation.pos.y : l.status.pos.y, 1.0f);
        }
    }
}

TEST(PanelLayout, TinyWindowsStillHaveAPixelOfViewInsideThem) {
    const glm::ivec2 sizes[] = {{1, 1},  {10, 1},  {1, 10},   {2, 2},    {3, 50},
                                {50, 3}, {20, 20}, {100, 60}, {4000, 1}, {1, 4000}};
    for (const glm::ivec2 size : sizes) {
        for (const ViewSurround surround : {ViewSurround::None, ViewSurround::Bars,
                                            ViewSurround::Panels, ViewSurround::PanelsAndDemo}) {
            const ViewRect v = viewRect(glm::vec2(size), size, kLayoutMetrics, surround);
            SCOPED_TRACE(::testing::Message() << size.x << "x" << size.y << " " << int(surround));
            EXPECT_GE(v.pixelSize.x, 1);
            EXPECT_GE(v.pixelSize.y, 1);
            EXPECT_GE(v.pixelPos.x, 0);
            EXPECT_GE(v.pixelPos.y, 0);
            EXPECT_LE(v.pixelPos.x + v.pixelSize.x, size.x);
            EXPECT_LE(v.pixelPos.y + v.pixelSize.y, size.y);
            EXPECT_GE(v.glBottom(size.y), 0);
            EXPECT_TRUE(std::isfinite(v.aspect()));
        }
    }
    // 1x1 and a zero size (a minimized window never gets here; clamped all the same).
    const ViewRect one = viewRect({1, 1}, {1, 1}, kLayoutMetrics, ViewSurround::PanelsAndDemo);
    EXPECT_EQ(one.pixelPos, glm::ivec2(0));
    EXPECT_EQ(one.pixelSize, glm::ivec2(1));
    const ViewRect zero = viewRect({0, 0}, {0, 0}, kLayoutMetrics, ViewSurround::Panels);
    EXPECT_EQ(zero.pixelSize, glm::ivec2(1));
}

TEST(PanelLayout, HighDpiFramebuffersGetTheSameRectangleInTheirPixels) {
    // A 2x framebuffer under a 1280x720 window (macOS, Wayland), the UI at scale 2 as well.
    const PanelMetrics metrics{2.0f, 38.0f, 70.0f};
    const ViewRect v = viewRect({1280, 720}, {2560, 1440}, metrics, ViewSurround::Panels);
    // left: min(520, 307.2) = 307.2, right: min(680, 384) = 384.
    EXPECT_EQ(v.pixelPos, glm::ivec2(615, 76));  // 307.2 * 2 rounded up, 38 * 2
    EXPECT_EQ(v.pixelSize, glm::ivec2(1792 - 615, 1440 - 140 - 76));
    EXPECT_FLOAT_EQ(v.pos.x, 307.5f);  // the pixel edge in UI units
    EXPECT_FLOAT_EQ(v.size.y * 2.0f, float(v.pixelSize.y));
    EXPECT_FLOAT_EQ(v.size.x / v.size.y, v.aspect());
}

TEST(PanelLayout, TheMouseIsTakenFromTheViewsCornerAndOnlyInsideIt) {
    const ViewRect v =
        viewRect({1280, 720}, {1280, 720}, kLayoutMetrics, ViewSurround::PanelsAndDemo);
    EXPECT_EQ(*mouseInView(v, {260.0f, 19.0f}), glm::vec2(0.0f));
    EXPECT_EQ(*mouseInView(v, {600.0f, 257.0f}), glm::vec2(340.0f, 238.0f));  // the centre
    EXPECT_EQ(*mouseInView(v, {939.5f, 494.5f}), glm::vec2(679.5f, 475.5f));
    EXPECT_FALSE(mouseInView(v, {940.0f, 100.0f}));      // the inspector's first column
    EXPECT_FALSE(mouseInView(v, {259.9f, 100.0f}));      // the left column
    EXPECT_FALSE(mouseInView(v, {600.0f, 10.0f}));       // the menu bar
    EXPECT_FALSE(mouseInView(v, {600.0f, 495.0f}));      // the demo
    EXPECT_FALSE(mouseInView(v, {600.0f, 700.0f}));      // the status bar
    EXPECT_FALSE(mouseInView(v, {-FLT_MAX, -FLT_MAX}));  // ImGui: no mouse
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(mouseInView(v, {nan, 100.0f}));
    // Without the UI the window is the view, and the mouse is where it is.
    const ViewRect whole = viewRect({1280, 720}, {1280, 720}, kLayoutMetrics, ViewSurround::None);
    EXPECT_EQ(*mouseInView(whole, {5.0f, 7.0f}), glm::vec2(5.0f, 7.0f));
    EXPECT_FALSE(mouseInView(whole, {1280.0f, 7.0f}));
}

// The demo's cubes, where sgview draws simple_transform at its default 1280x720 with the panels.
struct DemoCubes {
    ViewerSession session{SG_SOURCE_DIR "/assets", 1.0 / 64.0};
    render::SceneFrame frame;
    ViewRect view;

    explicit DemoCubes(ViewSurround surround) {
        EXPECT_TRUE(session.openLectureScene(0));
        view = viewRect({1280, 720}, {1280, 720}, kLayoutMetrics, surround);
        EXPECT_TRUE(session.flatten(view.pixelSize, frame));
    }
    // Where the node's centre is on the window.
    glm::vec2 onWindow(const char* path) {
        const glm::vec3 centre = session.scene().find(path).position();
        const glm::mat4 viewProjection = frame.frame.projection * frame.frame.view;
        return view.pos + projectSegment(viewProjection, centre, centre, view.size)->a;
    }
};

TEST(PanelLayout, TheDemosCubesAreInTheViewAndUnderNoPanel) {
    DemoCubes cubes(ViewSurround::PanelsAndDemo);
    EXPECT_EQ(viewSurround(cubes.session), ViewSurround::PanelsAndDemo);
    const std::vector<UiRect> panels = layoutPanels({1280, 720}, kLayoutMetrics, true);
    for (const char* path : {"CubeTransform/Green", "CubeTransform/Cyan", "CubeTransform/Yellow",
                             "CubeTransform/Magenta"}) {
        SCOPED_TRACE(path);
        const glm::vec2 at = cubes.onWindow(path);
        // Well inside: a cube's half width (some 40 pixels here) from every edge.
        const std::optional<glm::vec2> inView = mouseInView(cubes.view, at);
        ASSERT_TRUE(inView);
        EXPECT_GT(inView->x, 40.0f);
        EXPECT_LT(inView->x, cubes.view.size.x - 40.0f);
        for (const UiRect& panel : panels) {
            const glm::vec2 lo = panel.pos, hi = panel.pos + panel.size;
            EXPECT_FALSE(at.x >= lo.x && at.x < hi.x && at.y >= lo.y && at.y < hi.y);
        }
        // A click there picks that cube: the mouse taken from the view's corner, with its size.
        const Ray ray = rayThroughPixel(cubes.frame.frame.view, cubes.frame.frame.projection,
                                        *inView, cubes.view.size);
        const std::optional<PickHit> hit = pickNode(cubes.session.scene(), ray);
        ASSERT_TRUE(hit);
        EXPECT_EQ(hit->node.path(), path);
    }
}

TEST(PanelLayout, DrawnOverTheWholeWindowTheOuterCubesWereUnderThePanels) {
    // What the view used to be: the regression the rectangle mends.
    DemoCubes cubes(ViewSurround::None);
    const PanelLayout l = defaultPanelLayout({1280, 720}, kLayoutMetrics);
    EXPECT_GT(cubes.onWindow("CubeTransform/Magenta").x, l.inspector.pos.x);
    EXPECT_LT(cubes.onWindow("CubeTransform/Green").x, l.hierarchy.size.x);
}

TEST(PanelLayout, TheSurroundFollowsTheUiSwitchesAndTheScene) {
    ViewerSession session(SG_SOURCE_DIR "/assets", 1.0 / 64.0);
    EXPECT_EQ(viewSurround(session), ViewSurround::Panels);  // no scene yet
    ASSERT_TRUE(session.openLectureScene(2));                // simple_solar: no demo
    EXPECT_EQ(viewSurround(session), ViewSurround::Panels);
    ASSERT_TRUE(session.openLectureScene(0));
    EXPECT_EQ(viewSurround(session), ViewSurround::PanelsAndDemo);
    session.flags().panels = false;
    EXPECT_EQ(viewSurround(session), ViewSurround::Bars);
    session.flags().ui = false;
    EXPECT_EQ(viewSurround(session), ViewSurround::None);
}

}  // namespace
}  // namespace sg::viewer
