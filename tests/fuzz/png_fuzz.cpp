// libFuzzer harness for PNG reading (decodePng: the chunk walk, then stb_image). Inputs of even
// length get every chunk's CRC recomputed first, so that mutations also get past the walk to
// stb_image (random bytes almost never carry a right CRC); odd ones are decoded as they are. The
// only acceptable outcomes are an image within the caps whose pixel buffer has its size, or an
// sg::Error; anything else (a crash, a sanitizer report, another exception) is a bug. Also built
// without libFuzzer as png_fuzz_regressions, whose main() feeds it files.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string_view>
#include <vector>

#include "io/png_chunks.hpp"
#include "sg/core/error.hpp"
#include "sg/io/image.hpp"

namespace {

std::uint32_t readBigEndian(const std::uint8_t* p) {
    return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
           std::uint32_t(p[3]);
}

// Chunks start after the 8-byte signature: length, type, data, CRC of type and data.
void fixCrcs(std::vector<std::uint8_t>& png) {
    for (std::size_t at = 8; at + 12 <= png.size();) {
        const std::size_t length = readBigEndian(&png[at]);
        if (length > png.size() - at - 12)
            return;
        const std::uint32_t crc = sg::pngCrc32(std::span(png).subspan(at + 4, 4 + length));
        for (int i = 0; i < 4; ++i)
            png[at + 8 + length + std::size_t(i)] = std::uint8_t(crc >> (24 - 8 * i));
        at += 12 + length;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> png(data, data + size);
    if (size % 2 == 0)
        fixCrcs(png);
    try {
        const sg::Image image = sg::decodePng(png, "fuzz.png");
        sg::checkImage(image, "fuzz harness");  // throws sg::Error: a bug here, not bad input
    } catch (const sg::Error& e) {
        const std::string_view what = e.what();
        if (what.starts_with("fuzz harness")) {
            std::fprintf(stderr, "decodePng returned a malformed image: %s\n", e.what());
            std::abort();
        }
    }
    return 0;
}
