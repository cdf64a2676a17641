// sgview end to end on its outputs: a scripted run's --screenshot or --dump over a file its scene
// reads (a model's texture or buffer, known only once the scene has loaded) is a usage error,
// said before any window opens (so no display is needed here) and before anything is written.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "support/run_command.hpp"
#include "support/temp_folder.hpp"
#include "support/textured_model.hpp"

namespace {

namespace fs = std::filesystem;

struct ViewerRun {
    sg::test::TempFolder dir;
    ViewerRun() {
        sg::test::writeTexturedModel(dir, fs::path(SG_DIFF_DIR) / "base.png");
        fs::create_symlink("tex.png", dir / "link_tex.png");
    }
    sg::test::CommandOutcome run(const std::string& args) const {
        return sg::test::runCommand("cd '" + dir.path().string() + "' && timeout 60 '" + SG_VIEWER +
                                    "' " + args + " 2>&1");
    }
    std::string bytes(const fs::path& path) const {
        std::ifstream in(dir / path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), {}};
    }
};

TEST(ViewerOutputs, ScreenshotOverATextureIsAUsageError) {
    const ViewerRun viewer;
    const sg::test::CommandOutcome run =
        viewer.run("textured.gltf --frames 1 --screenshot tex.png");
    EXPECT_EQ(run.status, 2) << run.out;
    EXPECT_EQ(run.out,
              "sgview: --screenshot 'tex.png' is a file the scene reads ('tex.png'): writing it "
              "would destroy the input (see sgview --help)\n");
    EXPECT_EQ(viewer.bytes("tex.png"), viewer.bytes(fs::path(SG_DIFF_DIR) / "base.png"));
}

TEST(ViewerOutputs, ScreenshotOverAModelsTextureByALinkIsAUsageError) {
    const ViewerRun viewer;
    const sg::test::CommandOutcome run =
        viewer.run("textured_scene.json --frames 1 --screenshot link_tex.png");
    EXPECT_EQ(run.status, 2) << run.out;
    EXPECT_EQ(run.out,
              "sgview: --screenshot 'link_tex.png' is a file the scene reads ('tex.png'): writing "
              "it would destroy the input (see sgview --help)\n");
}

TEST(ViewerOutputs, DumpOverAModelOrBufferIsAUsageError) {
    const ViewerRun viewer;
    sg::test::CommandOutcome run =
        viewer.run("textured_scene.json --frames 1 --dump textured.gltf");
    EXPECT_EQ(run.status, 2) << run.out;
    EXPECT_EQ(run.out,
              "sgview: --dump 'textured.gltf' is a file the scene reads ('textured.gltf'): "
              "writing it would destroy the input (see sgview --help)\n");
    run = viewer.run("textured.gltf --frames 1 --dump ./tri.bin");
    EXPECT_EQ(run.status, 2) << run.out;
    EXPECT_EQ(run.out,
              "sgview: --dump './tri.bin' is a file the scene reads ('tri.bin'): writing it "
              "would destroy the input (see sgview --help)\n");
}

}  // namespace
