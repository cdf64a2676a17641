// Private: a PNG's bytes decoded to RGBA8 with every check decodePng() makes (signature, size
// caps, chunk structure and CRCs, palette indices), for callers that name the image their own way
// (the glTF importer: "<file>: /images/3").
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "sg/io/image.hpp"

namespace sg {

// Throws ParseError "<where>: <what is wrong>".
Image decodePngChecked(std::span<const std::uint8_t> bytes, const std::string& where);

}  // namespace sg
