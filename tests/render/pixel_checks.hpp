// render/pixel_checks.hpp: one pixel of a rendered image against the value the maths gives.
#pragma once

#include <gtest/gtest.h>

#include "sg/io/image.hpp"

namespace sg::test {

// Every channel of pixel (x, y) within `tolerance` of `expected`; `what` names the check.
inline void expectPixel(const Image& image, int x, int y, const Rgba8& expected, int tolerance,
                        const char* what) {
    const Rgba8 actual = image.pixel(x, y);
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(actual[c], expected[c], tolerance)
            << what << ": pixel (" << x << ", " << y << "), channel " << c;
    }
}

}  // namespace sg::test
