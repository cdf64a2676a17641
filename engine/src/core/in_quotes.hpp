// Private: a name in single quotes, as error messages quote what the user wrote ('Sunn'), with
// the bytes that could cut or garble the message written as \xHH (sg::printable()).
#pragma once

#include <string>
#include <string_view>

#include "sg/core/error.hpp"

namespace sg {

// Built with += rather than "'" + std::string(...): GCC 12 at -O3 warns (-Wrestrict, a false
// positive, PR 105329) about a literal prepended to a temporary string.
inline std::string inQuotes(std::string_view text) {
    std::string out;
    out.reserve(text.size() + 2);
    out += '\'';
    out += printable(text);
    out += '\'';
    return out;
}

}  // namespace sg
