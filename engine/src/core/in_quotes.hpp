// Private: a name in single quotes, as error messages quote what the user wrote ('Sunn').
#pragma once

#include <string>
#include <string_view>

namespace sg {

// Built with += rather than "'" + std::string(...): GCC 12 at -O3 warns (-Wrestrict, a false
// positive, PR 105329) about a literal prepended to a temporary string.
inline std::string inQuotes(std::string_view text) {
    std::string out;
    out.reserve(text.size() + 2);
    out += '\'';
    out += text;
    out += '\'';
    return out;
}

}  // namespace sg
