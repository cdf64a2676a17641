// sgview's command line: defaults, scripted runs, and the usage errors main() exits 2 on.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "sg/core/error.hpp"
#include "support/temp_folder.hpp"
#include "viewer_options.hpp"

namespace sg::viewer {
namespace {

ViewerOptions parse(std::vector<std::string_view> args) {
    return parseViewerOptions(args);
}

std::string usageError(std::vector<std::string_view> args) {
    try {
        parse(std::move(args));
    } catch (const Error& e) {
        EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
        return e.what();
    }
    return "(no error)";
}

TEST(ViewerOptions, Defaults) {
    const ViewerOptions o = parse({});
    EXPECT_TRUE(o.scene.empty());
    EXPECT_EQ(o.size.width, 1280);
    EXPECT_EQ(o.size.height, 720);
    EXPECT_FALSE(o.scripted());
}

TEST(ViewerOptions, ScriptedRun) {
    const ViewerOptions o =
        parse({"scene.json", "--frames", "90", "--dt=0.02", "--script", "keys.txt", "--size",
               "640x360", "--screenshot", "out.png", "--dump", "out.json", "--select", "A/B",
               "--camera", "orbit", "--no-ui", "--stats"});
    EXPECT_EQ(o.scene, "scene.json");
    EXPECT_EQ(o.frames, 90);
    EXPECT_EQ(o.dt, 0.02);
    EXPECT_EQ(o.script, "keys.txt");
    EXPECT_EQ(o.size.width, 640);
    EXPECT_EQ(o.size.height, 360);
    EXPECT_EQ(o.screenshot, "out.png");
    EXPECT_EQ(o.dump, "out.json");
    EXPECT_EQ(o.select, "A/B");
    EXPECT_EQ(o.camera, "orbit");
    EXPECT_TRUE(o.noUi);
    EXPECT_TRUE(o.stats);
    EXPECT_TRUE(parse({"--help"}).help);
}

TEST(ViewerOptions, UsageErrors) {
    EXPECT_EQ(usageError({"--frames", "0"}), "--frames wants a whole number 1..1000000, not '0'");
    EXPECT_EQ(usageError({"--frames", "ten"}),
              "--frames wants a whole number 1..1000000, not 'ten'");
    EXPECT_EQ(usageError({"--screenshot", "x.png"}),
              "--screenshot only applies to scripted runs: add --frames N");
    EXPECT_EQ(usageError({"--dt", "0.1"}), "--dt only applies to scripted runs: add --frames N");
    EXPECT_EQ(usageError({"--frames", "1", "--dt", "-1"}),
              "--dt wants a number of seconds > 0, not '-1'");
    EXPECT_EQ(usageError({"--size", "big"}),
              "--size wants WIDTHxHEIGHT, each 1..16384 (e.g. 1280x720), not 'big'");
    EXPECT_EQ(usageError({"a.json", "b.json"}),
              "too many arguments ('b.json'): give one scene file");
    EXPECT_EQ(usageError({"--fast"}), "unknown option '--fast'");
    EXPECT_EQ(usageError({"--frames"}), "--frames needs a value");
    EXPECT_EQ(usageError({"--frames", "1", "--frames", "3"}),
              "--frames given twice ('1', then '3')");
    EXPECT_EQ(usageError({"", "--frames", "1"}),
              "an empty argument where the scene file should be");
    EXPECT_EQ(usageError({"--camera", ""}),
              "--camera needs a camera's path or name, or 'orbit', not ''");
}

// Switches take no value: --stats=no used to pass for --stats, --no-ui=0 for --no-ui and
// --help=x for --help.
TEST(ViewerOptions, SwitchesTakeNoValue) {
    EXPECT_EQ(usageError({"--stats=no"}), "--stats takes no value ('no')");
    EXPECT_EQ(usageError({"--no-ui=0"}), "--no-ui takes no value ('0')");
    EXPECT_EQ(usageError({"--no-ui="}), "--no-ui takes no value ('')");
    EXPECT_EQ(usageError({"--help=x"}), "--help takes no value ('x')");
    EXPECT_EQ(usageError({"--help="}), "--help takes no value ('')");
}

// sg render refuses an -o that is no .png; --screenshot used to write PNG bytes into shot.jpg.
TEST(ViewerOptions, ScreenshotIsAPng) {
    EXPECT_EQ(usageError({"--frames", "1", "--screenshot", "shot.jpg"}),
              "--screenshot 'shot.jpg' must end in .png (sg writes PNG only)");
    EXPECT_EQ(parse({"--frames", "1", "--screenshot", "SHOT.PNG"}).screenshot, "SHOT.PNG");
}

// A scripted run's --dump over its own scene file (or key script) used to replace it.
TEST(ViewerOptions, OutputsAreNotTheScene) {
    const sg::test::TempFolder dir("viewer_options");
    const std::string scene = (dir / "scene.json").string();
    std::ofstream(scene) << "{}";
    const std::string link = (dir / "link.json").string();
    std::filesystem::create_symlink(scene, link);
    EXPECT_EQ(usageError({scene, "--frames", "1", "--dump", scene}),
              "--dump '" + scene + "' is the scene file ('" + scene +
                  "'): writing it would destroy the input");
    EXPECT_EQ(usageError({scene, "--frames", "1", "--dump", link}),
              "--dump '" + link + "' is the scene file ('" + scene +
                  "'): writing it would destroy the input");
    const std::string keys = (dir / "keys.txt").string();
    std::ofstream(keys) << "0 tap P\n";
    EXPECT_EQ(
        usageError({scene, "--frames", "1", "--script", keys, "--dump", keys}),
        "--dump '" + keys + "' is --script ('" + keys + "'): writing it would destroy the input");
    const std::string other = (dir / "out.json").string();
    EXPECT_EQ(parse({scene, "--frames", "1", "--dump", other}).dump, other);
}

// What the scene reads is known once it has loaded (viewer_app.cpp checks then, and again before
// writing): an output over one of those files is a usage error too, one main() would report.
TEST(ViewerOptions, OutputsAreNotWhatTheSceneReads) {
    const sg::test::TempFolder dir("viewer_options");
    const std::string texture = (dir / "tex.png").string();
    std::ofstream(texture) << "png";
    const std::string link = (dir / "link.png").string();
    std::filesystem::create_symlink(texture, link);
    const std::vector<std::filesystem::path> files = {dir / "scene.json", texture};
    ViewerOptions options = parse({"--frames", "1", "--screenshot", link});
    try {
        checkOutputsAreNotRead(options, files);
        ADD_FAILURE() << "no error";
    } catch (const Error& e) {
        EXPECT_TRUE(isUsageError(e));
        EXPECT_EQ(std::string(e.what()), "--screenshot '" + link +
                                             "' is a file the scene reads ('" + texture +
                                             "'): writing it would destroy the input");
    }
    options = parse({"--frames", "1", "--screenshot", (dir / "new.png").string()});
    EXPECT_NO_THROW(checkOutputsAreNotRead(options, files));
    EXPECT_FALSE(isUsageError(Error(ErrorCode::InvalidArgument, "another error")));
}

}  // namespace
}  // namespace sg::viewer
