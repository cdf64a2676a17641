// Private: glTF file URIs to file names. glTF URIs are RFC 3986 references, so a relative path
// may be percent-encoded ("Box%20With%20Spaces.bin"); tinygltf decodes them its own way, and the
// importer must know which name it will ask for.
#pragma once

#include <algorithm>
#include <optional>
#include <string>
#include <string_view>

namespace sg::io {

namespace detail {
inline int hexValue(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}
}  // namespace detail

// RFC 3986: each %XX (two hex digits) is that byte, every other character stands for itself
// ('+' included: it is form encoding, not URI encoding, that makes it a space). Empty for a '%'
// without two hex digits after it.
inline std::optional<std::string> percentDecoded(std::string_view uri) {
    std::string out;
    out.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        if (i + 2 >= uri.size())
            return std::nullopt;
        const int high = detail::hexValue(uri[i + 1]);
        const int low = detail::hexValue(uri[i + 2]);
        if (high < 0 || low < 0)
            return std::nullopt;
        out += char(high * 16 + low);
        i += 2;
    }
    return out;
}

// The name tinygltf 2.5 asks its file callbacks for (its dlib::urldecode): '+' becomes a space,
// '%' with at least two characters after it takes them as hex (a non-hex digit counting 0), and
// a '%' nearer the end stays. The importer maps that name back to the file it checked.
inline std::string tinygltfDecoded(std::string_view uri) {
    const auto nibble = [](char c) { return std::max(detail::hexValue(c), 0); };
    std::string out;
    out.reserve(uri.size());
    for (std::size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            out += ' ';
        } else if (uri[i] == '%' && uri.size() > i + 2) {
            out += char(nibble(uri[i + 1]) << 4 | nibble(uri[i + 2]));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

}  // namespace sg::io
