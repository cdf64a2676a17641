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

// {name, arguments, the whole output, the input file the output names}: each run exits 2 and
// leaves that input as it was.
struct OutputCase {
    const char* name;
    const char* args;
    const char* out;
    const char* input;
};
const OutputCase kOutputCases[] = {
    {"screenshot over a texture", "textured.gltf --frames 1 --screenshot tex.png",
     "sgview: --screenshot 'tex.png' is a file the scene reads ('tex.png'): writing it would "
     "destroy the input (see sgview --help)\n",
     "tex.png"},
    {"screenshot over a model's texture through a link",
     "textured_scene.json --frames 1 --screenshot link_tex.png",
     "sgview: --screenshot 'link_tex.png' is a file the scene reads ('tex.png'): writing it "
     "would destroy the input (see sgview --help)\n",
     "tex.png"},
    {"dump over a scene file's model", "textured_scene.json --frames 1 --dump textured.gltf",
     "sgview: --dump 'textured.gltf' is a file the scene reads ('textured.gltf'): writing it "
     "would destroy the input (see sgview --help)\n",
     "textured.gltf"},
    {"dump over a model's buffer", "textured.gltf --frames 1 --dump ./tri.bin",
     "sgview: --dump './tri.bin' is a file the scene reads ('tri.bin'): writing it would "
     "destroy the input (see sgview --help)\n",
     "tri.bin"},
};

TEST(ViewerOutputs, AnOutputOverAFileTheSceneReadsIsAUsageError) {
    for (const OutputCase& c : kOutputCases) {
        SCOPED_TRACE(c.name);
        const ViewerRun viewer;
        const std::string before = viewer.bytes(c.input);
        ASSERT_FALSE(before.empty());
        const sg::test::CommandOutcome run = viewer.run(c.args);
        EXPECT_EQ(run.status, 2) << run.out;
        EXPECT_EQ(run.out, c.out);
        EXPECT_EQ(viewer.bytes(c.input), before);
    }
}

}  // namespace
