#include "asset_locator.hpp"

#include <cstdlib>
#include <string>
#include <system_error>
#include <vector>

namespace sg::viewer {

namespace fs = std::filesystem;

namespace {

bool holdsAssets(const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "scenes" / kLectureScenes[0], ec);
}

}  // namespace

std::string environmentProblem(const AssetSearch& search) {
    if (search.environment.empty() || holdsAssets(search.environment))
        return {};
    return "SG_ASSETS_DIR '" + search.environment.string() + "' holds no scenes/" +
           std::string(kLectureScenes[0]) +
           " (it names the folder that holds scenes/); looking in the other places";
}

fs::path findAssetsDir(const AssetSearch& search) {
    std::vector<fs::path> candidates;
    if (!search.environment.empty())
        candidates.push_back(search.environment);
    if (!search.executable.empty()) {
        // <prefix>/bin/sgview -> <prefix>/share/scenegraph/assets, as the install rules put them.
        const fs::path prefix = search.executable.parent_path().parent_path();
        candidates.push_back(prefix / "share" / "scenegraph" / "assets");
    }
    if (!search.sourceTree.empty())
        candidates.push_back(search.sourceTree);
    for (const fs::path& dir : candidates) {
        std::error_code ec;
        if (holdsAssets(dir))
            return fs::weakly_canonical(dir, ec);
    }
    return {};
}

AssetSearch currentAssetSearch(const char* argv0) {
    AssetSearch search;
    if (const char* env = std::getenv("SG_ASSETS_DIR"); env != nullptr && *env != '\0')
        search.environment = env;
    std::error_code ec;
    search.executable = fs::read_symlink("/proc/self/exe", ec);
    if (ec && argv0 != nullptr)
        search.executable = fs::absolute(argv0, ec);
#ifdef SG_SOURCE_ASSETS_DIR
    search.sourceTree = SG_SOURCE_ASSETS_DIR;
#endif
    return search;
}

}  // namespace sg::viewer
