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

// stb_image's reason for its last failure, or "no reason given" where it has none (a null
// pointer before any failure).
std::string stbFailureReason();
// stb keeps the reason of its last failure, and some failures of a decode (a deflate block of the
// reserved type 3) set none, so a corrupt PNG read "corrupt PNG data (no SOI)", a JPEG word left
// by stbi_info's tries of other formats. Call clearStbFailureReason() right before the decode of
// an image whose header stb has read; stbDecodeFailureReason() then gives the decode's own
// reason, or "no reason given".
void clearStbFailureReason();
std::string stbDecodeFailureReason();

}  // namespace sg
