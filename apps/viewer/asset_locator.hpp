// apps/viewer/asset_locator.hpp: where sgview finds the lecture's scenes, built or installed.
//
// sgview runs from three places: the build tree (build/<preset>/apps/viewer/sgview), an install
// (<prefix>/bin/sgview with the assets in <prefix>/share/scenegraph/assets, as the top
// CMakeLists.txt installs them) and wherever a user copies it. The assets folder is looked up in
// that order of preference: $SG_ASSETS_DIR, the installed layout next to the executable, the
// source tree the executable was built from.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace sg::viewer {

// Keys 1 to 4, in the order docs/scene-format.md lists the lecture's scenes.
inline constexpr std::array<std::string_view, 4> kLectureScenes = {
    "simple_transform.json", "simple_car.json", "simple_solar.json", "simple_cube3d.json"};
// What sgview opens without a scene argument.
inline constexpr std::size_t kDefaultLectureScene = 2;  // simple_solar.json

struct AssetSearch {
    std::filesystem::path environment;  // $SG_ASSETS_DIR, empty when unset
    std::filesystem::path executable;   // the running program's path
    std::filesystem::path sourceTree;   // the source tree's assets/, compiled in
};

// The first candidate that holds scenes/<first lecture scene>; empty when none does.
std::filesystem::path findAssetsDir(const AssetSearch& search);
// What is wrong with $SG_ASSETS_DIR when it is set but holds no lecture scenes (a warning, since
// the other places are searched then); empty when it is unset or fine.
std::string environmentProblem(const AssetSearch& search);
// The search for this process: /proc/self/exe (argv[0] where that is unreadable), the
// environment and the source tree.
AssetSearch currentAssetSearch(const char* argv0);

}  // namespace sg::viewer
