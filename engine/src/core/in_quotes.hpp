// Private: a name in single quotes, as error messages quote what the user wrote ('Sunn'), with
// the bytes that could cut or garble the message written as \xHH (sg::printable()).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "sg/core/error.hpp"

namespace sg {

// Text longer than kQuotedBytes is cut there, with its length said: a 5 MB key name in an input
// script made a 5 MB message. (A cut may end inside a UTF-8 sequence; printable() escapes the
// stray bytes.)
inline constexpr std::size_t kQuotedBytes = 200;

// Built with += rather than "'" + std::string(...): GCC 12 at -O3 warns (-Wrestrict, a false
// positive, PR 105329) about a literal prepended to a temporary string.
inline std::string inQuotes(std::string_view text) {
    std::string out;
    out += '\'';
    if (text.size() <= kQuotedBytes) {
        out += printable(text);
        out += '\'';
        return out;
    }
    out += printable(text.substr(0, kQuotedBytes));
    out += "...' (";
    out += std::to_string(text.size());
    out += " bytes)";
    return out;
}

}  // namespace sg
