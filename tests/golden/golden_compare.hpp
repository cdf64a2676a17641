// golden/golden_compare.hpp: comparing a rendered image with its golden PNG, shared by the
// lecture-scene cases (golden_test.cpp) and the glTF ones (gltf_golden_test.cpp).
//
// With SG_UPDATE_GOLDENS=1 the image replaces the golden instead (README.md). On a mismatch the
// actual, expected and diff images are written under SG_GOLDEN_OUTPUT_DIR and their paths
// printed, with the numbers and the GL renderer that drew it.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "sg/io/image.hpp"
#include "sg/io/image_diff.hpp"
#include "sg/render/renderer.hpp"

namespace sg::test {

// A channel may be this many 8-bit steps off. llvmpipe is deterministic on one machine (the
// determinism test checks that), but its shading is float math compiled for the host's SIMD
// width, and LLVM may or may not fuse multiply-adds: other CPUs and Mesa versions land smooth
// shading a level or two away, most in dark tones, where the sRGB curve is steepest. 3 is that
// plus one step of headroom; a wrong colour or light is off by tens.
inline constexpr int kGoldenTolerance = 3;
// At most this fraction of the pixels may differ beyond the tolerance. Silhouette pixels take
// their colour from 4x MSAA coverage, and a vertex moved by a rounding difference can flip one
// sample, changing the pixel by a quarter of the edge's contrast: far beyond any tolerance, so
// those have to be counted instead. 0.05% is 38 pixels at 320x240: a few dozen flipped edge
// samples pass, while the smallest object in the lecture suite (the Moon, about 6x6 pixels)
// moving by its own width changes about 70 pixels and fails.
inline constexpr double kGoldenMaxFraction = 0.0005;

inline bool updatingGoldens() {
    const char* value = std::getenv("SG_UPDATE_GOLDENS");
    return value != nullptr && std::string_view(value) == "1";
}

// Compares `actual` with <SG_GOLDEN_DIR>/<name>.png (or rewrites it when updating).
inline void expectMatchesGolden(std::string_view name, const Image& actual,
                                const render::Renderer& renderer,
                                const ImageDiffOptions& options = {kGoldenTolerance,
                                                                   kGoldenMaxFraction}) {
    namespace fs = std::filesystem;
    const fs::path golden = fs::path(SG_GOLDEN_DIR) / (std::string(name) + ".png");
    if (updatingGoldens()) {
        writePng(golden, actual);
        std::printf("updated %s\n", golden.c_str());
        return;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; render it with\n"
                                    << "  SG_UPDATE_GOLDENS=1 ctest -R golden (see README.md)";
    const Image expected = readPng(golden);
    const ImageDiffResult result = compareImages(expected, actual, options);
    if (result.matches)
        return;

    const fs::path out = fs::path(SG_GOLDEN_OUTPUT_DIR);
    fs::create_directories(out);
    const std::string stem = (out / name).string();
    writePng(stem + ".actual.png", actual);
    writePng(stem + ".expected.png", expected);
    if (!result.sizeMismatch)
        writePng(stem + ".diff.png", makeDiffImage(expected, actual, options.tolerance));
    ADD_FAILURE() << name << ": " << describe(result, options) << "\n"
                  << "rendered with " << renderer.glRenderer() << ", " << renderer.glVersion()
                  << "\n"
                  << "  actual:   " << stem << ".actual.png\n"
                  << "  expected: " << stem << ".expected.png\n"
                  << (result.sizeMismatch ? "" : "  diff:     " + stem + ".diff.png\n")
                  << "If the change is intended, see tests/golden/README.md to update.";
}

}  // namespace sg::test
