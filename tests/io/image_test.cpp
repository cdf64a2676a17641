// Images in memory and as PNG files: round trips, and every way a PNG can be bad.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "sg/io/image.hpp"
#include "support/expect_error.hpp"
#include "support/file_size_limit.hpp"
#include "support/folder_entries.hpp"
#include "support/temp_folder.hpp"

namespace {

using sg::ErrorCode;
using sg::Image;
using sg::test::throwsError;

// A folder of its own per test, removed afterwards.
class ImageFileTest : public ::testing::Test {
  protected:
    const sg::test::TempFolder dir;

    std::filesystem::path writeBytes(const std::string& name, const std::vector<std::uint8_t>& b) {
        const std::filesystem::path path = dir / name;
        std::ofstream(path, std::ios::binary)
            .write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
        return path;
    }
};

Image gradient(int width, int height) {
    Image image = sg::makeImage(width, height);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.setPixel(x, y,
                           {std::uint8_t(x * 40), std::uint8_t(y * 50), std::uint8_t(x * y),
                            std::uint8_t(255 - x)});
        }
    }
    return image;
}

TEST(Image, MakeImageFillsEveryPixel) {
    const Image image = sg::makeImage(3, 2, {1, 2, 3, 4});
    EXPECT_EQ(image.width, 3);
    EXPECT_EQ(image.height, 2);
    ASSERT_EQ(image.pixels.size(), 24u);
    EXPECT_EQ(image.pixel(2, 1), (sg::Rgba8{1, 2, 3, 4}));
}

TEST(Image, PixelsAreRowMajorTopFirst) {
    Image image = sg::makeImage(4, 3);
    image.setPixel(1, 2, {9, 8, 7, 6});
    const std::size_t offset = (2 * 4 + 1) * 4;
    EXPECT_EQ(image.pixels[offset], 9);
    EXPECT_EQ(image.pixels[offset + 3], 6);
}

TEST(Image, FlipRowsReversesTheRows) {
    sg::Image image = sg::makeImage(2, 3);
    for (int y = 0; y < 3; ++y)
        image.setPixel(1, y, {std::uint8_t(y), 0, 0, 255});
    sg::flipRows(image);
    EXPECT_EQ(image.pixel(1, 0)[0], 2);
    EXPECT_EQ(image.pixel(1, 1)[0], 1);
    EXPECT_EQ(image.pixel(1, 2)[0], 0);
    sg::Image bad = image;
    bad.pixels.pop_back();
    EXPECT_THROW(sg::flipRows(bad), sg::Error);
}

TEST(Image, PixelAccessChecksBounds) {
    Image image = sg::makeImage(4, 3);
    EXPECT_TRUE(throwsError([&] { image.pixel(4, 0); }, ErrorCode::OutOfRange,
                            "Image::pixel(): pixel (4, 0) is outside the 4x3 image"));
    EXPECT_TRUE(throwsError([&] { image.setPixel(0, -1, {}); }, ErrorCode::OutOfRange,
                            "Image::setPixel(): pixel (0, -1) is outside the 4x3 image"));
    image.pixels.resize(8);  // a hand-made Image that lies about its size
    EXPECT_TRUE(throwsError([&] { image.pixel(3, 2); }, ErrorCode::InvalidArgument,
                            "Image::pixel(): pixel buffer is smaller than width * height * 4"));
}

TEST(Image, SizesAreCapped) {
    EXPECT_TRUE(throwsError([] { sg::makeImage(0, 5); }, ErrorCode::InvalidArgument,
                            "makeImage(): image size 0x5 is outside 1..16384 per side"));
    EXPECT_TRUE(throwsError([] { sg::makeImage(20000, 1); }, ErrorCode::InvalidArgument,
                            "makeImage(): image size 20000x1 is outside 1..16384 per side"));
    EXPECT_TRUE(
        throwsError([] { sg::makeImage(16384, 16384); }, ErrorCode::InvalidArgument,
                    "makeImage(): image size 16384x16384 exceeds the cap of 67108864 pixels"));
}

TEST(Image, CheckImageCatchesInconsistentBuffers) {
    const Image bad{2, 2, std::vector<std::uint8_t>(15)};
    EXPECT_TRUE(throwsError([&] { sg::checkImage(bad, "here()"); }, ErrorCode::InvalidArgument,
                            "here(): a 2x2 image needs 16 bytes of pixels, it has 15"));
    EXPECT_TRUE(throwsError([&] { sg::encodePng(bad); }, ErrorCode::InvalidArgument,
                            "encodePng(): a 2x2 image needs 16 bytes of pixels, it has 15"));
}

TEST(Png, RoundTripsInMemory) {
    const Image image = gradient(5, 4);
    const std::vector<std::uint8_t> png = sg::encodePng(image);
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png[1], 'P');
    const Image back = sg::decodePng(png);
    EXPECT_EQ(back.width, 5);
    EXPECT_EQ(back.height, 4);
    EXPECT_EQ(back.pixels, image.pixels);
}

// Only the header's size changed (its CRC no longer matches, which stb does not check): the
// message names the size as the header gives it (all 32 bits of it) and the cap, not "unknown
// image type" as stb's own limit said.
TEST(Png, AnImageTooLargeIsCalledThatFromItsHeader) {
    struct Size {
        std::uint32_t width, height;
        const char* message;  // after "decodePng(): 'big.png': image size "
    };
    for (const Size& size :
         {Size{30000, 30000, "30000x30000 is outside 1..16384 per side"},
          Size{0x80000000u, 1, "2147483648x1 is outside 1..16384 per side"},
          Size{0xFFFFFFFFu, 1, "4294967295x1 is outside 1..16384 per side"},
          Size{1, 0xFFFFFFFFu, "1x4294967295 is outside 1..16384 per side"},
          Size{16384, 16384, "16384x16384 exceeds the cap of 67108864 pixels"}}) {
        std::vector<std::uint8_t> png = sg::encodePng(gradient(2, 2));
        for (const auto& [at, value] : {std::pair{16u, size.width}, std::pair{20u, size.height}}) {
            for (unsigned i = 0; i < 4; ++i)  // big-endian
                png[at + i] = std::uint8_t(value >> (24 - 8 * i));
        }
        EXPECT_TRUE(throwsError([&] { sg::decodePng(png, "big.png"); }, ErrorCode::ParseError,
                                std::string("decodePng(): 'big.png': image size ") + size.message))
            << size.message;
    }
}

TEST_F(ImageFileTest, RoundTripsThroughAFile) {
    const Image image = gradient(7, 3);
    sg::writePng(dir / "g.png", image);
    const Image back = sg::readPng(dir / "g.png");
    EXPECT_EQ(back.width, 7);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.pixels, image.pixels);
}

TEST_F(ImageFileTest, MissingFileIsAnIoErrorNamingThePath) {
    const auto path = dir / "nope.png";
    EXPECT_TRUE(
        throwsError([&] { sg::readPng(path); }, ErrorCode::IoError,
                    "readPng(): cannot open '" + path.string() + "': No such file or directory"));
}

TEST_F(ImageFileTest, DirectoryIsAnIoError) {
    EXPECT_TRUE(
        throwsError([&] { sg::readPng(dir); }, ErrorCode::IoError,
                    "readPng(): '" + dir.path().string() + "': not a regular file (a directory)"));
}

TEST_F(ImageFileTest, UnwritablePathIsAnIoError) {
    const auto path = dir / "no" / "such" / "dir.png";
    EXPECT_TRUE(throwsError(
        [&] { sg::writePng(path, gradient(2, 2)); }, ErrorCode::IoError,
        "writePng(): cannot create '" + path.string() + "': No such file or directory"));
}

// A write that fails half way (here a file size limit; a full disk alike) used to leave the
// truncated PNG under the output name, with exit status 1 but a broken file for the next step.
TEST_F(ImageFileTest, FailedWriteLeavesNoTruncatedFile) {
    Image noise = sg::makeImage(64, 64);  // incompressible: about 16 KB of PNG
    std::uint32_t state = 12345;
    for (std::uint8_t& byte : noise.pixels) {
        state = state * 1664525u + 1013904223u;
        byte = std::uint8_t(state >> 24);
    }
    const auto path = dir / "noise.png";
    sg::writePng(path, gradient(3, 2));  // an older, good file
    std::string message;
    sg::test::withFileSizeLimit(4096, [&] {
        try {
            sg::writePng(path, noise);
        } catch (const sg::Error& e) {
            message = e.what();
        }
    });
    EXPECT_EQ(message, "writePng(): cannot write '" + path.string() + "': File too large");
    EXPECT_EQ(sg::test::folderEntries(path.parent_path()),
              std::vector<std::string>{path.filename().string()});
    const Image kept = sg::readPng(path);
    EXPECT_EQ(kept.pixels, gradient(3, 2).pixels);
}

TEST_F(ImageFileTest, WritingOverAFolderIsAnIoError) {
    const auto path = dir / "folder.png";
    std::filesystem::create_directory(path);
    EXPECT_TRUE(throwsError([&] { sg::writePng(path, gradient(2, 2)); }, ErrorCode::IoError,
                            "writePng(): cannot write '" + path.string() + "': Is a directory"));
    EXPECT_EQ(sg::test::folderEntries(path.parent_path()),
              std::vector<std::string>{path.filename().string()});
}

TEST_F(ImageFileTest, NotAPngIsAParseError) {
    const auto path = writeBytes("text.png", {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l'});
    EXPECT_TRUE(throwsError([&] { sg::readPng(path); }, ErrorCode::ParseError,
                            "readPng(): '" + path.string() + "': not a PNG file (bad signature)"));
    const auto empty = writeBytes("empty.png", {});
    EXPECT_TRUE(throwsError([&] { sg::readPng(empty); }, ErrorCode::ParseError,
                            "readPng(): '" + empty.string() + "': not a PNG file (bad signature)"));
}

TEST_F(ImageFileTest, TruncatedPngIsAParseError) {
    std::vector<std::uint8_t> png = sg::encodePng(gradient(16, 16));
    const struct {
        std::size_t keep;
        const char* problem;
    } cuts[] = {
        {8, "byte 8: no IHDR chunk"},
        {20, "byte 8: chunk 'IHDR' of 13 bytes runs past the end of the file"},
        {png.size() / 2, "byte 33: chunk 'IDAT' of 134 bytes runs past the end of the file"},
        // IEND's 12 bytes and the last of IDAT's
        {png.size() - 13, "byte 33: chunk 'IDAT' of 134 bytes runs past the end of the file"},
    };
    for (const auto& cut : cuts) {
        const auto path = writeBytes("cut.png", {png.begin(), png.begin() + long(cut.keep)});
        EXPECT_TRUE(
            throwsError([&] { sg::readPng(path); }, ErrorCode::ParseError,
                        "readPng(): '" + path.string() + "': corrupt PNG at " + cut.problem))
            << "kept " << cut.keep << " of " << png.size() << " bytes";
    }
}

TEST_F(ImageFileTest, CorruptPixelDataIsAParseError) {
    std::vector<std::uint8_t> png = sg::encodePng(gradient(16, 16));
    // Overwrite the middle of the compressed data (the IDAT chunk follows the 33-byte header).
    for (std::size_t i = 45; i < png.size() - 20; ++i)
        png[i] = std::uint8_t(i * 37);
    const auto path = writeBytes("garbage.png", png);
    EXPECT_TRUE(throwsError([&] { sg::readPng(path); }, ErrorCode::ParseError,
                            "readPng(): '" + path.string() +
                                "': corrupt PNG at byte 33: chunk 'IDAT': CRC 0xfead0706 does not "
                                "match its contents (0x57ba813d)"));
}

TEST(Png, HugeDimensionsInTheHeaderAreRefusedBeforeDecoding) {
    std::vector<std::uint8_t> png = sg::encodePng(gradient(4, 4));
    // IHDR width and height are big-endian at bytes 16..23; claim 100000 x 100000. stb checks
    // the header CRC only loosely, so the caps must catch this.
    const std::uint8_t big[4] = {0x00, 0x01, 0x86, 0xa0};
    std::copy(big, big + 4, png.begin() + 16);
    std::copy(big, big + 4, png.begin() + 20);
    EXPECT_TRUE(
        throwsError([&] { sg::decodePng(png, "huge"); }, ErrorCode::ParseError,
                    "decodePng(): 'huge': image size 100000x100000 is outside 1..16384 per side"));
}

}  // namespace
