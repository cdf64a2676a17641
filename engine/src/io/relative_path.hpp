// Private: the checks shared by every path a file may name (glTF URIs, scene files' models), so
// that what a file can reach is decided in one place: only paths below its own folder.
#pragma once

#include <string_view>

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

}  // namespace sg::io
