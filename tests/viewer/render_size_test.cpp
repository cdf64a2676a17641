// The size the renderer draws the view at: the view's own where it can, else the largest that the
// image caps and the driver's limit allow, with the view's aspect ratio. A window resized past
// them (16000x16000, 20000x300) ended sgview: Renderer::resize() refused the size.
#include <gtest/gtest.h>

#include <cstddef>

#include "render_size.hpp"
#include "sg/io/image.hpp"

namespace sg::viewer {
namespace {

std::size_t pixels(glm::ivec2 size) {
    return std::size_t(size.x) * std::size_t(size.y);
}

TEST(RenderSize, AViewThatCanBeDrawnIsDrawnAtItsOwnSize) {
    for (const glm::ivec2 size : {glm::ivec2(1, 1), glm::ivec2(1280, 720), glm::ivec2(8192, 8192),
                                  glm::ivec2(16384, 4096), glm::ivec2(16384, 1)}) {
        EXPECT_EQ(drawableSize(size, 16384), size);
    }
}

TEST(RenderSize, ABiggerViewIsScaledDownToTheCapsKeepingItsShape) {
    struct Case {
        glm::ivec2 wanted;
        int maxSide;
        glm::ivec2 drawn;
    };
    const Case cases[] = {
        {{20000, 300}, 16384, {16384, 245}},    // one side past 16384
        {{20000, 300}, 8192, {8192, 122}},      // the driver's limit is smaller
        {{20000, 300}, 0, {16384, 245}},        // no limit known: the image cap
        {{20000, 300}, 100000, {16384, 245}},   // a driver's beyond the image cap
        {{15400, 15756}, 16384, {8098, 8286}},  // the pixel cap, 8192x8192 in all
        {{100000, 1}, 16384, {16384, 1}},       // never below a pixel
    };
    for (const Case& c : cases) {
        const glm::ivec2 drawn = drawableSize(c.wanted, c.maxSide);
        EXPECT_EQ(drawn, c.drawn) << c.wanted.x << "x" << c.wanted.y << " at " << c.maxSide;
        EXPECT_LE(pixels(drawn), kMaxImagePixels);
        EXPECT_NO_THROW(checkImageSize(drawn.x, drawn.y, "drawableSize()"));
    }
}

TEST(RenderSize, TheNoteSaysBothSizes) {
    EXPECT_EQ(scaledViewNote({15400, 15756}, {8098, 8286}),
              "The view is 15400x15756 pixels, more than can be drawn: drawn at 8098x8286 and "
              "shown scaled");
}

}  // namespace
}  // namespace sg::viewer
