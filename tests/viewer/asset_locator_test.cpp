// Finding the lecture scenes: the environment first, then the installed layout, then the source.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "asset_locator.hpp"
#include "support/temp_folder.hpp"

namespace sg::viewer {
namespace {

namespace fs = std::filesystem;

class AssetLocator : public ::testing::Test {
  protected:
    fs::path makeAssets(const fs::path& dir) {
        fs::create_directories(dir / "scenes");
        std::ofstream(dir / "scenes" / std::string(kLectureScenes[0])) << "{}";
        return fs::weakly_canonical(dir);
    }
    const test::TempFolder root_;
};

TEST_F(AssetLocator, PrefersTheEnvironmentThenTheInstallThenTheSource) {
    const fs::path env = makeAssets(root_ / "env");
    const fs::path installed = makeAssets(root_ / "prefix" / "share" / "scenegraph" / "assets");
    const fs::path source = makeAssets(root_ / "source");
    const fs::path exe = root_ / "prefix" / "bin" / "sgview";
    EXPECT_EQ(findAssetsDir({env, exe, source}), env);
    EXPECT_EQ(findAssetsDir({{}, exe, source}), installed);
    EXPECT_EQ(findAssetsDir({{}, root_ / "elsewhere" / "sgview", source}), source);
    // A folder without the scenes does not count.
    EXPECT_EQ(findAssetsDir({root_ / "nothing", {}, source}), source);
    EXPECT_EQ(findAssetsDir({{}, {}, {}}), fs::path());
}

// A set $SG_ASSETS_DIR without the scenes is looked past, but said: pointing it at scenes/
// itself is an easy slip.
TEST_F(AssetLocator, AnEnvironmentFolderWithoutScenesIsSaid) {
    const fs::path assets = makeAssets(root_ / "assets");
    EXPECT_EQ(environmentProblem({assets, {}, {}}), "");
    EXPECT_EQ(environmentProblem({{}, {}, {}}), "");
    const fs::path scenes = assets / "scenes";
    EXPECT_EQ(environmentProblem({scenes, {}, {}}),
              "SG_ASSETS_DIR '" + scenes.string() +
                  "' holds no scenes/simple_transform.json (it names the folder that holds "
                  "scenes/); looking in the other places");
}

TEST(AssetLocatorBuildTree, FindsTheSourceTreesAssets) {
    const fs::path found = findAssetsDir(currentAssetSearch(nullptr));
    EXPECT_TRUE(fs::exists(found / "scenes" / "simple_solar.json")) << found;
}

}  // namespace
}  // namespace sg::viewer
