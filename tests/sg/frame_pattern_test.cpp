// apps/sg/frame_pattern.hpp: the printf subset that names the frames of `sg render --frames`.
#include <gtest/gtest.h>

#include "frame_pattern.hpp"
#include "support/expect_error.hpp"

namespace {

using sg::ErrorCode;
using sg::test::throwsError;
using sg::tool::FramePattern;

TEST(FramePattern, PadsToTheGivenWidth) {
    EXPECT_EQ(FramePattern::parse("out/frame_%04d.png").format(7), "out/frame_0007.png");
    EXPECT_EQ(FramePattern::parse("f%04d").format(123456), "f123456");  // never truncates
    EXPECT_EQ(FramePattern::parse("%d.png").format(0), "0.png");
    EXPECT_EQ(FramePattern::parse("a%01d").format(5), "a5");
    EXPECT_EQ(FramePattern::parse("a%09d").format(5), "a000000005");
}

TEST(FramePattern, DoublePercentIsALiteralPercent) {
    EXPECT_EQ(FramePattern::parse("100%%_%03d%%.png").format(1), "100%_001%.png");
}

TEST(FramePattern, RefusesWhatIsNotOneFrameNumber) {
    EXPECT_TRUE(throwsError([] { FramePattern::parse("out.png"); }, ErrorCode::InvalidArgument,
                            "frame pattern 'out.png' has no frame number (write the frame number "
                            "as %d or %04d, a literal % as %%)"));
    EXPECT_TRUE(throwsError([] { FramePattern::parse("%d_%d.png"); }, ErrorCode::InvalidArgument,
                            "frame pattern '%d_%d.png' has more than one frame number (write the "
                            "frame number as %d or %04d, a literal % as %%)"));
    EXPECT_TRUE(throwsError([] { FramePattern::parse("%s.png"); }, ErrorCode::InvalidArgument,
                            "frame pattern '%s.png' has '%s', which is not a frame number (write "
                            "the frame number as %d or %04d, a literal % as %%)"));
    EXPECT_TRUE(throwsError([] { FramePattern::parse("x%"); }, ErrorCode::InvalidArgument,
                            "frame pattern 'x%' has '%', which is not a frame number (write the "
                            "frame number as %d or %04d, a literal % as %%)"));
    EXPECT_TRUE(
        throwsError([] { FramePattern::parse("%4d.png"); }, ErrorCode::InvalidArgument,
                    "frame pattern '%4d.png' has '%4d'; only %d and %01d .. %09d are understood "
                    "(write the frame number as %d or %04d, a literal % as %%)"));
    EXPECT_TRUE(
        throwsError([] { FramePattern::parse("%010d.png"); }, ErrorCode::InvalidArgument,
                    "frame pattern '%010d.png' has '%010d'; only %d and %01d .. %09d are "
                    "understood (write the frame number as %d or %04d, a literal % as %%)"));
    EXPECT_TRUE(
        throwsError([] { FramePattern::parse("%00d.png"); }, ErrorCode::InvalidArgument,
                    "frame pattern '%00d.png' has '%00d'; only %d and %01d .. %09d are understood "
                    "(write the frame number as %d or %04d, a literal % as %%)"));
}

TEST(FramePattern, LooksLikePatternSeesOnlyFrameNumbers) {
    EXPECT_TRUE(FramePattern::looksLikePattern("frame_%04d.png"));
    EXPECT_TRUE(FramePattern::looksLikePattern("%d"));
    EXPECT_FALSE(FramePattern::looksLikePattern("out.png"));
    EXPECT_FALSE(FramePattern::looksLikePattern("100%%d.png"));  // a literal "%d"
    EXPECT_FALSE(FramePattern::looksLikePattern("50%.png"));
}

}  // namespace
