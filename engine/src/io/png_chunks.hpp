// Private: the chunk structure of a PNG file, checked before stb_image decodes it. stb_image
// skips the CRC-32 of every chunk, so a damaged file whose data still inflates would be compared
// as whatever it decodes to; this walk catches that and names the chunk.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace sg {

// Throws ParseError "<where>: corrupt PNG at byte 41: chunk 'IDAT': ..." for a chunk that runs past
// the end of the file, a CRC that does not match, a first chunk other than a 13-byte IHDR, a
// palette image without a PLTE of 1..256 entries or with a tRNS of more alpha values than its
// PLTE has entries, a second PLTE, no IDAT, or no IEND; and "<where>: corrupt PNG data: ..." for
// IDAT chunks too short to inflate to the image IHDR declares. Bytes after IEND are
// ignored, as decoders do. The 8-byte signature is the caller's to check.
void checkPngChunks(std::span<const std::uint8_t> bytes, const std::string& where);

// stb_image keeps a palette in a 256-entry array that it does not clear, so a pixel whose index is
// past a shorter palette would read whatever was there. For a palette image whose PLTE has fewer
// than 256 entries: the file with its PLTE padded to 256 entries of (fill, fill, fill), the CRC
// recomputed, and how many entries the file had; nothing for any other image. For a file that
// checkPngChunks() passed.
struct PaddedPalette {
    std::vector<std::uint8_t> bytes;
    std::size_t entries = 0;
};
std::optional<PaddedPalette> padPalette(std::span<const std::uint8_t> bytes, std::uint8_t fill);

// The width and height a PNG's IHDR chunk gives (bytes 16-23, big-endian), as they are written
// (up to 2^32 - 1 each), or nothing when the bytes do not start with the signature and an IHDR
// chunk. For messages about the size before anything else is read: stb_image refuses a header
// beyond its own limits as "unknown image type" and would report no size at all.
struct PngSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};
std::optional<PngSize> pngHeaderSize(std::span<const std::uint8_t> bytes);

// The CRC-32 that PNG puts after each chunk (ISO 3309, as zlib's), of `bytes`: the chunk's type
// and data.
std::uint32_t pngCrc32(std::span<const std::uint8_t> bytes);

}  // namespace sg
