// Private: the chunk structure of a PNG file, checked before stb_image decodes it. stb_image
// skips the CRC-32 of every chunk, so a damaged file whose data still inflates would be compared
// as whatever it decodes to; this walk catches that and names the chunk.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace sg {

// Throws ParseError "<where>: corrupt PNG at byte 41: chunk 'IDAT': ..." for a chunk that runs past
// the end of the file, a CRC that does not match, a first chunk other than a 13-byte IHDR, a
// palette image without a PLTE of 1..256 entries, no IDAT, or no IEND. Bytes after IEND are
// ignored, as decoders do. The 8-byte signature is the caller's to check.
void checkPngChunks(std::span<const std::uint8_t> bytes, const std::string& where);

// The CRC-32 that PNG puts after each chunk (ISO 3309, as zlib's), of `bytes`: the chunk's type
// and data.
std::uint32_t pngCrc32(std::span<const std::uint8_t> bytes);

}  // namespace sg
