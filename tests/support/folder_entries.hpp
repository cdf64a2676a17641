// Test support: the names of what a folder holds, sorted, for checking that a write left nothing
// behind but its file (writeWholeFile()'s temporaries have names of their own, with a pid and a
// random part, so a test cannot look for one by name).
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace sg::test {

inline std::vector<std::string> folderEntries(const std::filesystem::path& dir) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace sg::test
