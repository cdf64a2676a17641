#include "io/png_chunks.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string_view>

#include "core/in_quotes.hpp"
#include "sg/core/error.hpp"

namespace sg {

namespace {

constexpr std::size_t kSignatureBytes = 8;
// PNG limits a chunk's length to 2^31 - 1 so that it fits a signed 32-bit integer.
constexpr std::uint32_t kMaxChunkLength = 0x7fffffffu;
constexpr std::uint8_t kPaletteColourType = 3;

// The CRC-32 of ISO 3309 (and zlib, gzip), reflected, polynomial 0xedb88320, as PNG defines it.
constexpr std::array<std::uint32_t, 256> makeCrcTable() {
    std::array<std::uint32_t, 256> table{};
    for (std::uint32_t n = 0; n < 256; ++n) {
        std::uint32_t c = n;
        for (int k = 0; k < 8; ++k)
            c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
        table[n] = c;
    }
    return table;
}

constexpr std::array<std::uint32_t, 256> kCrcTable = makeCrcTable();

std::uint32_t bigEndian(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
           std::uint32_t(p[3]);
}

std::string hex(std::uint32_t value) {
    char text[11];
    std::snprintf(text, sizeof text, "0x%08x", value);
    return text;
}

// A chunk type is four ASCII letters; anything else is printed as hex so the message stays text.
std::string typeName(const std::uint8_t* p) {
    for (int i = 0; i < 4; ++i) {
        const bool letter = (p[i] >= 'A' && p[i] <= 'Z') || (p[i] >= 'a' && p[i] <= 'z');
        if (!letter)
            return hex(bigEndian(p));
    }
    return inQuotes(std::string_view(reinterpret_cast<const char*>(p), 4));
}

// What an IHDR's data (13 bytes) says of the pixel data that follows it.
struct PngHeader {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint8_t bitDepth = 0;
    std::uint8_t colourType = 0;
    std::uint8_t interlace = 0;
};

PngHeader readHeader(const std::uint8_t* data) {
    return {bigEndian(data), bigEndian(data + 4), data[8], data[9], data[12]};
}

// Deflate spends at least one bit on every Huffman code, and a match (a length code and a
// distance code) gives at most 258 bytes: 2 bits for 258 bytes, 1032 bytes out for a byte in.
// Stored blocks and literals give less, and the zlib header and checksum nothing. zlib's own
// best is about 1029:1 (all zeros at level 9); a stream built for 1032:1 is in the tests.
constexpr std::uint64_t kMaxInflateRatio = 1032;

// Bits a pixel of the image takes, or nothing for a colour type, bit depth or interlace method
// PNG does not define: stb_image refuses those itself, naming them.
std::optional<std::uint64_t> bitsPerPixel(const PngHeader& h) {
    // Samples a pixel by colour type: grey, -, RGB, palette index, grey + alpha, -, RGBA.
    static constexpr std::uint64_t kChannels[7] = {1, 0, 3, 1, 2, 0, 4};
    if (h.colourType > 6 || kChannels[h.colourType] == 0)
        return std::nullopt;
    const std::uint8_t d = h.bitDepth;
    if ((d != 1 && d != 2 && d != 4 && d != 8 && d != 16) || h.interlace > 1)
        return std::nullopt;
    return kChannels[h.colourType] * d;
}

// The inflated size of a PNG's pixel data: each row a filter byte and then its pixels packed to
// whole bytes, over the seven reduced images of Adam7 interlacing (those that have pixels) or
// the one whole image. Exact up to 2^64 bytes: within the image caps, which callers check first
// (a header can state 2^32 - 1 a side, up to 2^68 bytes).
std::uint64_t pixelDataBytes(const PngHeader& h, std::uint64_t bits) {
    const auto image = [&](std::uint64_t columns, std::uint64_t rows) -> std::uint64_t {
        return columns == 0 ? 0 : rows * (1 + (columns * bits + 7) / 8);
    };
    if (h.interlace == 0)
        return image(h.width, h.height);
    // Adam7: pass p holds the pixels at (x0 + i dx, y0 + j dy).
    static constexpr std::uint64_t kPasses[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8},
                                                    {2, 0, 4, 4}, {0, 2, 2, 4}, {1, 0, 2, 2},
                                                    {0, 1, 1, 2}};
    const auto count = [](std::uint64_t size, std::uint64_t first, std::uint64_t step) {
        return size > first ? (size - first + step - 1) / step : 0;
    };
    std::uint64_t total = 0;
    for (const auto& [x0, y0, dx, dy] : kPasses)
        total += image(count(h.width, x0, dx), count(h.height, y0, dy));
    return total;
}

// stb_image allocates the whole decoded image before it finds the data short, so a 100-byte file
// declaring 8192x8192 16-bit RGBA reserves a gigabyte (and fails as "outofmem" under a memory
// limit); refusing here costs nothing. No valid file is refused: the bound is deflate's own.
void checkDataLength(const PngHeader& header, std::uint64_t dataBytes, const std::string& where) {
    const std::optional<std::uint64_t> bits = bitsPerPixel(header);
    if (!bits)
        return;
    const std::uint64_t needed = pixelDataBytes(header, *bits);
    const std::uint64_t most = dataBytes * kMaxInflateRatio;
    if (most >= needed)
        return;
    throw Error(ErrorCode::ParseError,
                where + ": corrupt PNG data: " + std::to_string(dataBytes) +
                    " bytes in 'IDAT' inflate to at most " + std::to_string(most) +
                    ", fewer than the " + std::to_string(needed) + " bytes of a " +
                    std::to_string(header.width) + "x" + std::to_string(header.height) +
                    (header.interlace ? " interlaced" : "") + " image of " + std::to_string(*bits) +
                    "-bit pixels");
}

}  // namespace

std::optional<PngSize> pngHeaderSize(std::span<const std::uint8_t> bytes) {
    static constexpr std::uint8_t kSignature[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 24 ||
        !std::equal(std::begin(kSignature), std::end(kSignature), bytes.begin()) ||
        std::string_view(reinterpret_cast<const char*>(bytes.data()) + 12, 4) != "IHDR")
        return std::nullopt;
    return PngSize{bigEndian(bytes.data() + 16), bigEndian(bytes.data() + 20)};
}

std::uint32_t pngCrc32(std::span<const std::uint8_t> bytes) {
    std::uint32_t c = 0xffffffffu;
    for (const std::uint8_t b : bytes)
        c = kCrcTable[(c ^ b) & 0xffu] ^ (c >> 8);
    return c ^ 0xffffffffu;
}

void checkPngChunks(std::span<const std::uint8_t> bytes, const std::string& where) {
    const auto fail = [&](std::size_t at, const std::string& what) {
        throw Error(ErrorCode::ParseError,
                    where + ": corrupt PNG at byte " + std::to_string(at) + ": " + what);
    };
    std::size_t at = kSignatureBytes;
    PngHeader header;
    std::uint32_t paletteEntries = 0;  // 0: no PLTE yet
    bool haveData = false;
    std::uint64_t dataBytes = 0;  // of all IDAT chunks
    for (int index = 0;; ++index) {
        if (bytes.size() - at < 12)
            fail(at, index == 0 ? "no IHDR chunk" : "no IEND chunk: the file ends early");
        const std::uint32_t length = bigEndian(&bytes[at]);
        const std::uint8_t* type = &bytes[at + 4];
        // Only for messages: a file may have thousands of chunks, and a good one needs no names.
        const auto name = [&] { return "chunk " + typeName(type); };
        if (length > kMaxChunkLength || length > bytes.size() - at - 12)
            fail(at,
                 name() + " of " + std::to_string(length) + " bytes runs past the end of the file");
        const std::span<const std::uint8_t> typeAndData = bytes.subspan(at + 4, 4 + length);
        const std::uint32_t stored = bigEndian(&bytes[at + 8 + length]);
        const std::uint32_t computed = pngCrc32(typeAndData);
        if (stored != computed) {
            fail(at, name() + ": CRC " + hex(stored) + " does not match its contents (" +
                         hex(computed) + ")");
        }
        const std::string_view kind(reinterpret_cast<const char*>(type), 4);
        if (index == 0) {
            if (kind != "IHDR" || length != 13)
                fail(at, "the first chunk is " + typeName(type) + " of " + std::to_string(length) +
                             " bytes, not a 13-byte 'IHDR'");
            header = readHeader(&bytes[at + 8]);
        } else if (kind == "PLTE") {
            // stb_image would take the last one into the palette array it does not clear, so a
            // pixel index past a short second palette would read the first one's colours, and
            // padPalette() pads only the first.
            if (paletteEntries > 0)
                fail(at, "a second 'PLTE' chunk (a PNG has at most one palette)");
            if (length == 0 || length % 3 != 0 || length > 256 * 3)
                fail(at, name() + " of " + std::to_string(length) +
                             " bytes is not 1 to 256 RGB entries");
            paletteEntries = length / 3;
        } else if (kind == "tRNS" && header.colourType == kPaletteColourType &&
                   paletteEntries > 0 && length > paletteEntries) {
            // stb_image refuses this ("bad tRNS len"), but only against the PLTE it sees, and
            // padPalette() gives it 256 entries.
            fail(at, name() + " of " + std::to_string(length) +
                         " bytes holds more alpha values than the palette's " +
                         std::to_string(paletteEntries) + " entries");
        } else if (kind == "IDAT") {
            if (header.colourType == kPaletteColourType && paletteEntries == 0)
                fail(at, "a palette image has no 'PLTE' chunk before its pixel data");
            haveData = true;
            dataBytes += length;
        } else if (kind == "IEND") {
            if (!haveData)
                fail(at, "no 'IDAT' chunk (pixel data) before 'IEND'");
            checkDataLength(header, dataBytes, where);
            return;
        }
        at += 12 + length;
    }
}

std::optional<PaddedPalette> padPalette(std::span<const std::uint8_t> bytes, std::uint8_t fill) {
    constexpr std::size_t kColourTypeAt = kSignatureBytes + 8 + 9;  // in IHDR's data
    if (bytes[kColourTypeAt] != kPaletteColourType)
        return std::nullopt;
    std::size_t at = kSignatureBytes;
    while (std::string_view(reinterpret_cast<const char*>(&bytes[at + 4]), 4) != "PLTE")
        at += 12 + bigEndian(&bytes[at]);
    const std::size_t length = bigEndian(&bytes[at]);
    if (length == 256 * 3)
        return std::nullopt;
    PaddedPalette out{{}, length / 3};
    out.bytes.reserve(bytes.size() + 256 * 3 - length);
    const auto put32 = [&](std::uint32_t v) {
        for (int shift = 24; shift >= 0; shift -= 8)
            out.bytes.push_back(std::uint8_t(v >> shift));
    };
    out.bytes.insert(out.bytes.end(), bytes.begin(), bytes.begin() + std::ptrdiff_t(at));
    put32(256 * 3);
    const std::size_t typeAt = out.bytes.size();
    out.bytes.insert(out.bytes.end(), bytes.begin() + std::ptrdiff_t(at + 4),
                     bytes.begin() + std::ptrdiff_t(at + 8 + length));
    out.bytes.insert(out.bytes.end(), 256 * 3 - length, fill);
    put32(pngCrc32(std::span(out.bytes).subspan(typeAt)));
    out.bytes.insert(out.bytes.end(), bytes.begin() + std::ptrdiff_t(at + 12 + length),
                     bytes.end());
    return out;
}

}  // namespace sg
