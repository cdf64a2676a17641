// Golden images: the lecture's scenes rendered headless (OSMesa, llvmpipe) at a few simulated
// times and compared with the PNGs in tests/golden/. They pin down the whole path from scene file
// to pixels: loading, behaviours, the transform tree, flattenScene and the renderer. A change that
// moves, recolours or drops anything fails here even when every unit test passes.
//
// When a case fails it writes <case>.actual.png, .expected.png and .diff.png (differences in red)
// under golden_output/ in the build tree and prints their paths. To accept new pictures after an
// intended change, see README.md: SG_UPDATE_GOLDENS=1 rewrites the goldens in the source tree.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>

#include "golden_compare.hpp"
#include "sg/io/image.hpp"
#include "sg/io/image_diff.hpp"
#include "sg/io/input_script.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/platform/osmesa/osmesa_context.hpp"
#include "sg/render/renderer.hpp"
#include "sg/render/scene_frame.hpp"
#include "sg/scene/simulation.hpp"

namespace {

namespace fs = std::filesystem;

// The limits (3 levels; 0.05% of the pixels beyond them; none more than 64 off; a mean excess
// of 0.0045) and why: golden_compare.hpp.

struct GoldenCase {
    std::string_view name;   // the golden file's stem, and the test's name
    std::string_view scene;  // relative to the project's source directory
    double time = 0.0;       // simulated seconds
    std::string_view input;  // key presses, in tests/golden/; empty for none
    int width = 320;         // modest, so the whole suite stays fast
    int height = 240;
};

void PrintTo(const GoldenCase& c, std::ostream* out) {
    *out << c.name;
}

// Each scene at rest (0 s) and on its way (1.5 s, 4 s: orbits a quarter and two thirds round,
// the car at both ends of its bounce, the capsule above and below the plane). The cube folds
// and unfolds with Space presses; the transform scene's Mover is driven with W and A. The last
// scene has no camera and no light, for flattenScene's framing camera and default light.
constexpr GoldenCase kCases[] = {
    {"simple_transform_0s", "assets/scenes/simple_transform.json", 0.0, ""},
    {"simple_transform_1.5s", "assets/scenes/simple_transform.json", 1.5, ""},
    {"simple_transform_4s", "assets/scenes/simple_transform.json", 4.0, ""},
    {"simple_transform_mover_1s", "assets/scenes/simple_transform.json", 1.0,
     "transform_mover.txt"},
    {"simple_car_0s", "assets/scenes/simple_car.json", 0.0, ""},
    {"simple_car_1.5s", "assets/scenes/simple_car.json", 1.5, ""},
    {"simple_car_4s", "assets/scenes/simple_car.json", 4.0, ""},
    {"simple_solar_0s", "assets/scenes/simple_solar.json", 0.0, ""},
    {"simple_solar_1.5s", "assets/scenes/simple_solar.json", 1.5, ""},
    {"simple_solar_4s", "assets/scenes/simple_solar.json", 4.0, ""},
    {"simple_cube3d_0s", "assets/scenes/simple_cube3d.json", 0.0, "cube3d_fold_unfold.txt"},
    {"simple_cube3d_0.5s", "assets/scenes/simple_cube3d.json", 0.5, "cube3d_fold_unfold.txt"},
    {"simple_cube3d_1.5s", "assets/scenes/simple_cube3d.json", 1.5, "cube3d_fold_unfold.txt"},
    {"simple_cube3d_4s", "assets/scenes/simple_cube3d.json", 4.0, "cube3d_fold_unfold.txt"},
    {"framing_no_camera", "tests/golden/framing_no_camera.json", 0.0, ""},
};

// One OSMesa context and renderer per test; gtest_discover_tests runs every test in its own
// process anyway, so sharing one across tests would save nothing under ctest.
struct Headless {
    sg::OsMesaContext context;  // declared first: it must outlive the renderer
    sg::render::Renderer renderer;
    Headless(int width, int height) : renderer(&sg::OsMesaContext::getProcAddress, width, height) {}
};

sg::Image renderCase(sg::render::Renderer& renderer, const GoldenCase& c) {
    sg::Scene scene =
        sg::loadSceneFile(fs::path(SG_SOURCE_DIR) / c.scene, sg::BehaviourRegistry::withBuiltins());
    std::optional<sg::InputScript> script;
    if (!c.input.empty())
        script = sg::InputScript::load(fs::path(SG_GOLDEN_DIR) / c.input);
    sg::simulate(scene, c.time, sg::kDefaultTimeStep, script ? &*script : nullptr);
    const sg::render::SceneFrame frame = sg::render::flattenScene(scene, {"", c.width, c.height});
    return renderer.renderToImage(frame.frame);
}

std::string testName(const ::testing::TestParamInfo<GoldenCase>& info) {
    std::string name(info.param.name);
    for (char& ch : name) {
        if (ch == '.')
            ch = '_';  // gtest names are identifiers
    }
    return name;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheCommittedImage) {
    const GoldenCase& c = GetParam();
    Headless headless(c.width, c.height);
    RecordProperty("gl_renderer", headless.renderer.glRenderer());
    RecordProperty("gl_version", headless.renderer.glVersion());
    const sg::Image actual = renderCase(headless.renderer, c);
    sg::test::expectMatchesGolden(c.name, actual, headless.renderer);
}

INSTANTIATE_TEST_SUITE_P(Lecture, Golden, ::testing::ValuesIn(kCases), testName);

// The tolerances above are for other machines; on one machine the same frame must come out the
// same, byte for byte: rendered again by the same renderer, and rebuilt from the file.
TEST(GoldenDeterminism, SameFrameTwiceGivesIdenticalBytes) {
    const GoldenCase c{"solar", "assets/scenes/simple_solar.json", 4.0,
                       ""};  // every behaviour has run
    Headless headless(c.width, c.height);
    sg::Scene scene =
        sg::loadSceneFile(fs::path(SG_SOURCE_DIR) / c.scene, sg::BehaviourRegistry::withBuiltins());
    sg::simulate(scene, c.time);
    const sg::render::SceneFrame frame = sg::render::flattenScene(scene, {"", c.width, c.height});
    const sg::Image first = headless.renderer.renderToImage(frame.frame);
    const sg::Image second = headless.renderer.renderToImage(frame.frame);
    const sg::Image rebuilt = renderCase(headless.renderer, c);
    ASSERT_EQ(first.pixels.size(), std::size_t(c.width) * c.height * 4);
    EXPECT_TRUE(first.pixels == second.pixels) << sg::describe(sg::compareImages(first, second));
    EXPECT_TRUE(first.pixels == rebuilt.pixels) << sg::describe(sg::compareImages(first, rebuilt));
}

}  // namespace
