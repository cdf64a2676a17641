// The pixel data's length against the image its header declares (engine/src/io/png_chunks.cpp):
// a file whose 'IDAT' chunks could not inflate to the image is refused before stb_image
// allocates the image, and no valid file is, however well it compresses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "io/png_chunks.hpp"
#include "sg/io/image.hpp"
#include "support/expect_error.hpp"

namespace png_data_length {

using Bytes = std::vector<std::uint8_t>;

// Found by png_fuzz, with their CRCs recomputed as the harness does: 100 bytes declaring a
// 4866x4098 16-bit grey image, and a 512x12032 16-bit RGBA one, each with 43 bytes of IDAT.
// stb_image reserved the whole image for each before it found the data short.
const Bytes kFuzzGrey16 = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x13, 0x02, 0x00, 0x00, 0x10, 0x02, 0x10, 0x00, 0x00, 0x00, 0x00, 0x57,
    0x87, 0xb0, 0xbf, 0x00, 0x00, 0x00, 0x2b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60,
    0x50, 0xf5, 0xca, 0x9f, 0x00, 0x00, 0x13, 0x02, 0x00, 0x00, 0x10, 0xf4, 0x3d, 0x0b, 0xd9,
    0xb4, 0x19, 0x19, 0xd5, 0xbc, 0x0b, 0x49, 0x45, 0x4e, 0x44, 0xa2, 0xe9, 0x57, 0x3c, 0x63,
    0xef, 0x23, 0x3f, 0x1d, 0x00, 0xd1, 0x23, 0x0c, 0xc2, 0x1c, 0xad, 0x45, 0x7f, 0x00, 0x00,
    0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
const Bytes kFuzzRgba16 = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x2f, 0x00, 0x10, 0x06, 0x00, 0x00, 0x00, 0x0a,
    0x82, 0x50, 0xe5, 0x00, 0x00, 0x00, 0x2b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60,
    0x50, 0xf5, 0xca, 0x9f, 0xb2, 0xf3, 0x1e, 0xb3, 0x86, 0x6f, 0xd1, 0xf4, 0x3d, 0x0f, 0xd9,
    0xb4, 0x19, 0x19, 0xd5, 0xbc, 0x0b, 0xa6, 0xee, 0xb8, 0xcf, 0xa2, 0xe9, 0x57, 0x3c, 0x63,
    0xef, 0x23, 0x76, 0x1d, 0x00, 0xd1, 0x23, 0x0c, 0xc2, 0xd5, 0x30, 0x6f, 0x7f, 0x00, 0x00,
    0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

void put32(Bytes& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(std::uint8_t(v >> shift));
}

void appendChunk(Bytes& out, const char* type, const Bytes& data) {
    put32(out, std::uint32_t(data.size()));
    const std::size_t typeAt = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put32(out, sg::pngCrc32(std::span(out).subspan(typeAt)));
}

// The IHDR's interlace byte set to Adam7, its CRC recomputed.
Bytes interlaced(Bytes png) {
    png[8 + 8 + 12] = 1;
    const std::uint32_t crc = sg::pngCrc32(std::span(png).subspan(12, 4 + 13));
    for (int i = 0; i < 4; ++i)
        png[29 + std::size_t(i)] = std::uint8_t(crc >> (24 - 8 * i));
    return png;
}

// Deflate at its densest: one literal zero, then each run of 258 more is a 1-bit length code
// (285) and a 1-bit distance code (1), so `size` zero bytes take about size / 1032 bytes.
Bytes densestZlibOfZeros(std::size_t size) {
    Bytes out = {0x78, 0x01};
    std::uint32_t pending = 0;
    int count = 0;
    const auto bits = [&](std::uint32_t value, int n) {  // least significant bit first
        pending |= value << count;
        for (count += n; count >= 8; count -= 8, pending >>= 8)
            out.push_back(std::uint8_t(pending));
    };
    const auto code = [&](std::uint32_t value, int n) {  // a Huffman code: its top bit first
        for (int i = n - 1; i >= 0; --i)
            bits((value >> i) & 1u, 1);
    };
    bits(1, 1);  // the final block
    bits(2, 2);  // dynamic codes
    bits(286 - 257, 5);
    bits(1 - 1, 5);   // one distance code
    bits(18 - 4, 4);  // code length codes, in the order below: 18, 0, 2 and 1 take 2 bits each
    for (const int length : {0, 0, 2, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 2})
        bits(std::uint32_t(length), 3);
    // Code lengths (code-length codes 0: 00, 1: 01, 2: 10, 18: 11, a run of zeros): literal 0
    // 2 bits, 1..255 unused, end of block 2 bits, lengths 257..284 unused, 285 1 bit; distance 1
    // one bit. Canonically: 285 is '0', literal 0 '10', end of block '11', distance 1 '0'.
    const auto zeros = [&](int n) {
        for (; n >= 11; n -= std::min(n, 138)) {
            code(3, 2);
            bits(std::uint32_t(std::min(n, 138) - 11), 7);
        }
        for (; n > 0; --n)
            code(0, 2);
    };
    code(2, 2);
    zeros(255);
    code(2, 2);
    zeros(28);
    code(1, 2);
    code(1, 2);
    code(2, 2);  // literal 0
    std::size_t left = size - 1;
    for (; left >= 258; left -= 258)
        code(0, 2);  // length 258, distance 1
    for (; left > 0; --left)
        code(2, 2);
    code(3, 2);  // end of block
    if (count > 0)
        out.push_back(std::uint8_t(pending));
    // Adler-32 of `size` zeros: a = 1, b = size.
    put32(out, std::uint32_t((size % 65521) << 16 | 1));
    return out;
}

// A 16-bit RGBA PNG of `side` x `side` transparent black pixels whose IDAT is
// densestZlibOfZeros() of its `pixelDataBytes` (filter bytes included).
Bytes densestRgba16(std::uint32_t side, std::size_t pixelDataBytes) {
    Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes header;
    put32(header, side);
    put32(header, side);
    header.insert(header.end(), {16, 6, 0, 0, 0});
    appendChunk(png, "IHDR", header);
    appendChunk(png, "IDAT", densestZlibOfZeros(pixelDataBytes));
    appendChunk(png, "IEND", {});
    return png;
}

struct TooShortCase {
    const char* name;
    std::function<Bytes()> file;
    std::string message;  // after "decodePng(): 'f.png': corrupt PNG data: "
};

// The sizes are rows * (1 + bytes of a row's pixels): 4098 * (1 + 4866 * 2) and
// 12032 * (1 + 512 * 8); interlaced, the sum over the seven passes of their rows * (1 + their
// row's bytes), 39889421 (by Python, independently).
const TooShortCase kTooShortCases[] = {
    {"FuzzGrey16", [] { return kFuzzGrey16; },
     "43 bytes in 'IDAT' inflate to at most 44376, fewer than the 39885834 bytes of a 4866x4098 "
     "image of 16-bit pixels"},
    {"FuzzRgba16", [] { return kFuzzRgba16; },
     "43 bytes in 'IDAT' inflate to at most 44376, fewer than the 49295104 bytes of a 512x12032 "
     "image of 64-bit pixels"},
    {"FuzzGrey16Interlaced", [] { return interlaced(kFuzzGrey16); },
     "43 bytes in 'IDAT' inflate to at most 44376, fewer than the 39889421 bytes of a 4866x4098 "
     "interlaced image of 16-bit pixels"},
};

void PrintTo(const TooShortCase& c, std::ostream* out) {
    *out << c.name;
}

class PngDataTooShort : public ::testing::TestWithParam<TooShortCase> {};

TEST_P(PngDataTooShort, IsRefusedBeforeDecoding) {
    const TooShortCase& c = GetParam();
    EXPECT_TRUE(sg::test::throwsError([&] { sg::decodePng(c.file(), "f.png"); },
                                      sg::ErrorCode::ParseError,
                                      "decodePng(): 'f.png': corrupt PNG data: " + c.message));
}

INSTANTIATE_TEST_SUITE_P(Table, PngDataTooShort, ::testing::ValuesIn(kTooShortCases),
                         [](const auto& info) { return std::string(info.param.name); });

// 2048 x 2048 (16 MiB of RGBA8, half a second) is about as small as shows the bound must be
// deflate's own: a bound of 1029:1 would refuse this file (checked below), and zlib at level 9
// gets 1028.8:1 on a blank 8192 x 8192 image. Interlacing is left to the exact sizes above.
TEST(PngDataLength, DeflateAtItsDensestStillDecodes) {
    const std::size_t size = 2048 * (1 + 2048 * 8);
    const Bytes png = densestRgba16(2048, size);
    const std::size_t idatBytes = png.size() - 8 - 25 - 12 - 12;
    EXPECT_LT(idatBytes * 1029, size);
    const sg::Image image = sg::decodePng(png, "densest.png");
    ASSERT_EQ(image.width, 2048);
    ASSERT_EQ(image.height, 2048);
    EXPECT_EQ(image.pixel(2047, 2047), (sg::Rgba8{0, 0, 0, 0}));
}

// stb gives no reason for a deflate block of the reserved type 3, and its reason was then the one
// that stbi_info's try of the JPEG format had left: "corrupt PNG data (no SOI)".
TEST(PngDataLength, AFailureStbGivesNoReasonForSaysSo) {
    Bytes png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    Bytes header;
    put32(header, 1);
    put32(header, 1);
    header.insert(header.end(), {8, 0, 0, 0, 0});  // 8-bit grey
    appendChunk(png, "IHDR", header);
    appendChunk(png, "IDAT", {0x78, 0x01, 0x07, 0, 0, 0, 0, 0});  // final block, type 3
    appendChunk(png, "IEND", {});
    EXPECT_TRUE(
        sg::test::throwsError([&] { sg::decodePng(png, "type3.png"); }, sg::ErrorCode::ParseError,
                              "decodePng(): 'type3.png': corrupt PNG data (no reason given)"));
}

TEST(PngDataLength, ABlackImageOfOurOwnEncoderDecodes) {
    const sg::Image black = sg::makeImage(1024, 1024, {0, 0, 0, 255});
    EXPECT_EQ(sg::decodePng(sg::encodePng(black), "black.png").pixels, black.pixels);
}

}  // namespace png_data_length
