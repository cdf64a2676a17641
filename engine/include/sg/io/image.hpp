// sg/io/image.hpp: 8-bit RGBA images in memory, and reading and writing them as PNG files.
//
// An Image is what the renderer reads back and what golden tests compare: width x height pixels,
// four bytes each (R, G, B, A), rows stored top row first with no padding. The bytes are whatever
// the producer put there; for rendered frames they are sRGB-encoded colour with linear alpha.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>
#include <vector>

#include "sg/io/whole_file.hpp"

namespace sg {

using Rgba8 = std::array<std::uint8_t, 4>;

// Caps on what the engine will allocate for one image, so that a corrupt or hostile PNG header
// (or a typo in a requested size) gives an error instead of a multi-gigabyte allocation.
inline constexpr int kMaxImageDimension = 16384;
inline constexpr std::size_t kMaxImagePixels = std::size_t(8192) * 8192;  // 256 MiB of RGBA8

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, top row first

    // Pixel (x, y) with y = 0 the top row. Throws OutOfRange outside the image.
    Rgba8 pixel(int x, int y) const;
    void setPixel(int x, int y, const Rgba8& value);
};

// Size checks shared by everything that makes or accepts an Image.
//   checkImageSize: width and height in 1..kMaxImageDimension, and at most kMaxImagePixels pixels;
//   checkImage: that, plus pixels.size() == width * height * 4 (a hand-built Image may lie).
// `where` starts the error message, e.g. "writePng(out.png)".
void checkImageSize(int width, int height, std::string_view where);
void checkImage(const Image& image, std::string_view where);

// A width x height image with every pixel set to `fill`. Throws InvalidArgument past the caps.
Image makeImage(int width, int height, const Rgba8& fill = {0, 0, 0, 0});

// Reverses the order of the rows in place: OpenGL reads pixels bottom row first, Images are top
// row first. Throws InvalidArgument for an inconsistent Image (see checkImage).
void flipRows(Image& image);

// PNG files. Any PNG that stb_image decodes (grey, grey+alpha, RGB, palette, 16-bit) is
// converted to RGBA8; files that are not PNG (by signature), truncated, corrupt (a chunk's CRC,
// length or order wrong, data that does not inflate, 'IDAT' chunks too short to inflate to the
// declared image even at deflate's densest, 1032:1, a palette index past the palette) or over
// the caps throw ParseError naming the path and the reason; unreadable or unwritable files throw
// IoError. A palette of fewer than 256 entries costs a second decode (to find such indices).
// writePng() writes the file whole or not at all (sg/io/whole_file.hpp): a failed
// write (a full disk, say) leaves no truncated PNG, and whatever was at `path` before stays;
// with MissingFolders::Create it makes the folders on the way first (sg render's and sgview's
// outputs), "writePng(): cannot create the folder '<folder>': <reason>" when it cannot.
Image readPng(const std::filesystem::path& path);
void writePng(const std::filesystem::path& path, const Image& image,
              MissingFolders folders = MissingFolders::Fail);

// The same, in memory. `name` only labels error messages (e.g. where the bytes came from).
Image decodePng(std::span<const std::uint8_t> bytes, std::string_view name = "<memory>");
std::vector<std::uint8_t> encodePng(const Image& image);

}  // namespace sg
