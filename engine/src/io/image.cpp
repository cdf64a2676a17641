#include "sg/io/image.hpp"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>

#include "core/in_quotes.hpp"
#include "io/png_chunks.hpp"
#include "io/png_decode.hpp"
#include "sg/core/error.hpp"
#include "sg/io/regular_file.hpp"
#include "sg/io/whole_file.hpp"

namespace sg {

namespace {

// Bigger than any PNG of an image within the pixel cap could reasonably be; checked before the
// whole file is read so that pointing readPng at a huge file fails fast.
constexpr std::uintmax_t kMaxPngFileBytes = std::uintmax_t(1) << 30;

constexpr std::array<std::uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::string quoted(const std::filesystem::path& path) {
    return inQuotes(path.string());
}

std::string systemReason() {
    return std::strerror(errno);
}

struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

std::size_t pixelOffset(const Image& image, int x, int y, std::string_view where) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) {
        throw Error(ErrorCode::OutOfRange, std::string(where) + ": pixel (" + std::to_string(x) +
                                               ", " + std::to_string(y) + ") is outside the " +
                                               std::to_string(image.width) + "x" +
                                               std::to_string(image.height) + " image");
    }
    const std::size_t offset = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 4;
    if (offset + 4 > image.pixels.size()) {
        throw Error(ErrorCode::InvalidArgument,
                    std::string(where) + ": pixel buffer is smaller than width * height * 4");
    }
    return offset;
}

}  // namespace

Rgba8 Image::pixel(int x, int y) const {
    const std::size_t o = pixelOffset(*this, x, y, "Image::pixel()");
    return {pixels[o], pixels[o + 1], pixels[o + 2], pixels[o + 3]};
}

void Image::setPixel(int x, int y, const Rgba8& value) {
    const std::size_t o = pixelOffset(*this, x, y, "Image::setPixel()");
    std::memcpy(&pixels[o], value.data(), 4);
}

namespace {

// Wide enough for any size a PNG header can state (2^32 - 1 a side), so that the message gives
// the size the file has.
void checkSize(std::int64_t width, std::int64_t height, std::string_view where) {
    const std::string size = std::to_string(width) + "x" + std::to_string(height);
    if (width < 1 || height < 1 || width > kMaxImageDimension || height > kMaxImageDimension) {
        throw Error(ErrorCode::InvalidArgument,
                    std::string(where) + ": image size " + size + " is outside 1.." +
                        std::to_string(kMaxImageDimension) + " per side");
    }
    if (std::size_t(width) * std::size_t(height) > kMaxImagePixels) {
        throw Error(ErrorCode::InvalidArgument, std::string(where) + ": image size " + size +
                                                    " exceeds the cap of " +
                                                    std::to_string(kMaxImagePixels) + " pixels");
    }
}

}  // namespace

void checkImageSize(int width, int height, std::string_view where) {
    checkSize(width, height, where);
}

void checkImage(const Image& image, std::string_view where) {
    checkImageSize(image.width, image.height, where);
    const std::size_t expected = std::size_t(image.width) * std::size_t(image.height) * 4;
    if (image.pixels.size() != expected) {
        throw Error(ErrorCode::InvalidArgument,
                    std::string(where) + ": a " + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + " image needs " + std::to_string(expected) +
                        " bytes of pixels, it has " + std::to_string(image.pixels.size()));
    }
}

Image makeImage(int width, int height, const Rgba8& fill) {
    checkImageSize(width, height, "makeImage()");
    Image image{width, height, {}};
    image.pixels.resize(std::size_t(width) * std::size_t(height) * 4);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        std::memcpy(&image.pixels[i], fill.data(), 4);
    }
    return image;
}

void flipRows(Image& image) {
    checkImage(image, "flipRows()");
    // A row at a time through a scratch row: a second full-size buffer would cost more in fresh
    // pages than the copying itself.
    const std::size_t row = std::size_t(image.width) * 4;
    std::vector<std::uint8_t> scratch(row);
    for (int top = 0, bottom = image.height - 1; top < bottom; ++top, --bottom) {
        std::uint8_t* a = &image.pixels[std::size_t(top) * row];
        std::uint8_t* b = &image.pixels[std::size_t(bottom) * row];
        std::memcpy(scratch.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, scratch.data(), row);
    }
}

namespace {
// What stb says of an empty buffer, which clearStbFailureReason() gives it: no decode of a file
// that stb took for an image ends with this.
constexpr std::string_view kClearedReason = "unknown image type";
}  // namespace

void clearStbFailureReason() {
    const stbi_uc none = 0;
    int width = 0, height = 0, channels = 0;
    stbi_info_from_memory(&none, 0, &width, &height, &channels);
}

std::string stbFailureReason() {
    const char* reason = stbi_failure_reason();
    return reason == nullptr || *reason == '\0' ? "no reason given" : reason;
}

std::string stbDecodeFailureReason() {
    const std::string reason = stbFailureReason();
    return reason == kClearedReason ? "no reason given" : reason;
}

namespace {

// stb's decoding of a file whose size and chunks are checked.
Image decodeChecked(std::span<const std::uint8_t> bytes, const std::string& where) {
    const int length = int(bytes.size());
    // stb's reading of the header first, still before it allocates anything.
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
        throw Error(ErrorCode::ParseError,
                    where + ": corrupt PNG header (" + stbFailureReason() + ")");
    }
    try {
        checkImageSize(width, height, where);
    } catch (const Error& e) {
        throw Error(ErrorCode::ParseError, e.what());
    }
    // stb's flip-on-load is process-wide state that other libstb users (a glTF importer) may
    // set; the per-thread override keeps rows top first here whatever they chose.
    stbi_set_flip_vertically_on_load_thread(0);
    clearStbFailureReason();
    std::unique_ptr<stbi_uc, void (*)(void*)> data(
        stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4),
        stbi_image_free);
    if (!data) {
        throw Error(ErrorCode::ParseError,
                    where + ": corrupt PNG data (" + stbDecodeFailureReason() + ")");
    }
    Image image{width, height, {}};
    image.pixels.assign(data.get(), data.get() + std::size_t(width) * std::size_t(height) * 4);
    return image;
}

}  // namespace

// `where` is "function(): 'name'" (or the glTF importer's "<file>: /images/i"), so every
// message names the caller and the file.
Image decodePngChecked(std::span<const std::uint8_t> bytes, const std::string& where) {
    if (bytes.size() < kPngSignature.size() ||
        std::memcmp(bytes.data(), kPngSignature.data(), kPngSignature.size()) != 0) {
        throw Error(ErrorCode::ParseError, where + ": not a PNG file (bad signature)");
    }
    // Room for a palette padded to 256 entries (the palette check below).
    if (bytes.size() > std::size_t(INT_MAX) - 256 * 3) {
        throw Error(ErrorCode::ParseError, where + ": file too large");
    }
    // The size from the IHDR chunk first (bytes 16-23, big-endian), so that an image too large
    // is called that: stb refuses one beyond its own limits as "unknown image type".
    if (const std::optional<PngSize> size = pngHeaderSize(bytes)) {
        try {
            checkSize(size->width, size->height, where);
        } catch (const Error& e) {
            throw Error(ErrorCode::ParseError, e.what());
        }
    }
    checkPngChunks(bytes, where);
    // A palette shorter than 256 entries is decoded padded twice, with black and with white: a
    // pixel that differs between the two has an index past the palette.
    if (const std::optional<PaddedPalette> dark = padPalette(bytes, 0x00)) {
        Image image = decodeChecked(dark->bytes, where);
        const Image light = decodeChecked(padPalette(bytes, 0xff)->bytes, where);
        const auto mismatch =
            std::mismatch(image.pixels.begin(), image.pixels.end(), light.pixels.begin()).first;
        if (mismatch != image.pixels.end()) {
            const std::size_t pixel = std::size_t(mismatch - image.pixels.begin()) / 4;
            throw Error(ErrorCode::ParseError,
                        where + ": corrupt PNG: pixel (" +
                            std::to_string(pixel % std::size_t(image.width)) + ", " +
                            std::to_string(pixel / std::size_t(image.width)) +
                            ") has a palette index past the palette's " +
                            std::to_string(dark->entries) + " entries");
        }
        return image;
    }
    return decodeChecked(bytes, where);
}

Image decodePng(std::span<const std::uint8_t> bytes, std::string_view name) {
    return decodePngChecked(bytes, "decodePng(): '" + std::string(name) + "'");
}

Image readPng(const std::filesystem::path& path) {
    requireRegularFile(path, "readPng()");  // before fopen(): a FIFO would block
    File file(std::fopen(path.c_str(), "rb"));
    if (!file) {
        throw Error(ErrorCode::IoError,
                    "readPng(): cannot open " + quoted(path) + ": " + systemReason());
    }
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (ec) {
        throw Error(ErrorCode::IoError,
                    "readPng(): cannot read " + quoted(path) + ": " + ec.message());
    }
    if (size > kMaxPngFileBytes) {
        throw Error(ErrorCode::ParseError, "readPng(): " + quoted(path) + " is " +
                                               std::to_string(size) +
                                               " bytes, more than any PNG within the image caps");
    }
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
    if (!bytes.empty() && std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) {
        throw Error(ErrorCode::IoError,
                    "readPng(): cannot read " + quoted(path) + ": " + systemReason());
    }
    return decodePngChecked(bytes, "readPng(): " + quoted(path));
}

namespace {

// stb_image_write by default tries all five PNG filters on every row and deflates at level 8.
// For rendered frames (flat colours, smooth gradients) the "Up" filter at level 4 gives files
// about as small (38,439 bytes against 38,500 for simple_solar at 1280x720) in about half the
// time (60 ms against 110 ms). stb keeps these settings in globals, so they are set once, before
// the first encode, and never changed after: concurrent encoders then only read them.
void configurePngEncoder() {
    static const bool configured = [] {
        stbi_write_force_png_filter = 2;  // Up
        stbi_write_png_compression_level = 4;
        return true;
    }();
    (void)configured;
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image) {
    checkImage(image, "encodePng()");
    configurePngEncoder();
    std::vector<std::uint8_t> out;
    auto append = [](void* context, void* data, int size) {
        auto* bytes = static_cast<std::vector<std::uint8_t>*>(context);
        const auto* begin = static_cast<const std::uint8_t*>(data);
        bytes->insert(bytes->end(), begin, begin + size);
    };
    if (!stbi_write_png_to_func(append, &out, image.width, image.height, 4, image.pixels.data(),
                                image.width * 4)) {
        throw Error(ErrorCode::IoError, "encodePng(): stb_image_write failed to encode the image");
    }
    return out;
}

void writePng(const std::filesystem::path& path, const Image& image, MissingFolders folders) {
    checkImage(image, "writePng(): " + quoted(path));
    const std::vector<std::uint8_t> bytes = encodePng(image);
    writeWholeFile(path, std::as_bytes(std::span(bytes)), "writePng()", folders);
}

}  // namespace sg
