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
// The fraction alone let a few pixels far off pass: the Moon spun at 100 instead of 120 degrees
// per second (turned 30 degrees wrong at 1.5 s) changes 36 pixels, under the 38, by up to 67
// levels. No channel may be further off than 64: that fails it, and today's renders, bit-exact
// on one host, pass with 0. Pitfall: it is tight for the edge samples the fraction excuses. A
// camera moved by 1/100 of a pixel flips samples by up to 61 levels, by 1/30 of a pixel up to
// 83, so a host whose llvmpipe moves an edge may fail here and need its goldens re-rendered
// (README.md) where the fraction alone would have passed.
inline constexpr int kGoldenMaxDifference = 64;
// The mean beyond the tolerance, over all channels (ImageDiffResult::meanExcessDifference): it
// grows with how many pixels are off and how far, and not with shading drift inside the
// tolerance. The Moon above gives 0.0051; moving the camera by 1/30 of a pixel, which flips
// about 20 edge pixels, gives 0.0036 at most over the three solar times; 0.0045 is between.
inline constexpr double kGoldenMaxMeanExcess = 0.0045;

// The lecture suite's limits, all four.
inline constexpr ImageDiffOptions kGoldenOptions{kGoldenTolerance, kGoldenMaxFraction,
                                                 kGoldenMaxDifference, kGoldenMaxMeanExcess};

inline bool updatingGoldens() {
    const char* value = std::getenv("SG_UPDATE_GOLDENS");
    return value != nullptr && std::string_view(value) == "1";
}

// Compares `actual` with <SG_GOLDEN_DIR>/<name>.png (or rewrites it when updating).
inline void expectMatchesGolden(std::string_view name, const Image& actual,
                                const render::Renderer& renderer,
                                const ImageDiffOptions& options = kGoldenOptions) {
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
