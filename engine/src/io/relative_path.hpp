// Private: the checks shared by every path a file may name (glTF URIs, scene files' models), so
// that what a file can reach is decided in one place: only paths below its own folder.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace sg::io {

// "/x", "\\x" and "C:..." (a drive letter, on any platform: a file must not depend on one).
inline bool isAbsolutePath(std::string_view path) {
    return !path.empty() &&
           (path[0] == '/' || path[0] == '\\' || (path.size() > 1 && path[1] == ':'));
}

// A ".." segment, with '/' or '\\' as the separator.
inline bool hasParentSegment(std::string_view path) {
    std::size_t start = 0;
    while (start <= path.size()) {
        std::size_t end = path.find_first_of("/\\", start);
        if (end == std::string_view::npos)
            end = path.size();
        if (path.substr(start, end - start) == "..")
            return true;
        start = end + 1;
    }
    return false;
}

// Why `file` (a path below `folder`) cannot be read, or empty when it can: it must resolve,
// symbolic links followed, inside the folder (`folderName` in the message) to a regular file.
inline std::string fileInsideProblem(const std::filesystem::path& folder,
                                     const std::filesystem::path& file,
                                     std::string_view folderName) {
    // Both made absolute first: weakly_canonical() leaves a relative path relative when its
    // first element does not exist ("nope.gltf" for a scene file in the current folder), and a
    // relative path never shares the absolute base's elements.
    std::error_code baseError;
    std::error_code fileError;
    const std::filesystem::path base = std::filesystem::weakly_canonical(
        std::filesystem::absolute(folder.empty() ? "." : folder, baseError), baseError);
    const std::filesystem::path resolved =
        std::filesystem::weakly_canonical(std::filesystem::absolute(file, fileError), fileError);
    const auto [baseEnd, fileAt] =
        std::mismatch(base.begin(), base.end(), resolved.begin(), resolved.end());
    if (baseError || fileError || baseEnd != base.end())
        return "resolves outside " + std::string(folderName);
    std::error_code statusError;
    const auto status = std::filesystem::status(file, statusError);
    if (!std::filesystem::exists(status))
        return "no such file";
    if (!std::filesystem::is_regular_file(status))
        return "not a regular file";
    return {};
}

}  // namespace sg::io
