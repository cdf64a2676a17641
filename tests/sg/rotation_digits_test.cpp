// `sg rotation --digits N`: the answers' numbers rounded to N decimal places (JsonLineWriter's
// decimals), and without it exactly as before.
#include <limits>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "json_line_writer.hpp"
#include "rotation_request.hpp"

namespace {

std::string writtenRounded(double value, std::optional<int> decimals) {
    sg::tool::JsonLineWriter out(decimals);
    out.key("x").number(value);
    return std::move(out).finish();
}

TEST(RotationDigits, NumbersRoundToTheDecimalPlaces) {
    struct Case {
        double value;
        int decimals;
        const char* text;
    };
    const Case cases[] = {
        {7.0167092985348752e-15, 6, "0.0"},   // rounding noise of a zero is 0
        {-7.0167092985348752e-15, 6, "0.0"},  // never -0
        {-0.0, 3, "0.0"},
        {180.0, 6, "180.0"},  // trailing zeros dropped, one kept after the point
        {0.70710678118654757, 3, "0.707"},
        {0.70710678118654757, 4, "0.7071"},
        {-0.70710678118654757, 2, "-0.71"},
        {0.5, 0, "0.0"},  // the double 0.5 rounds to even, as fixed notation rounds
        {1.5, 0, "2.0"},
        {-1.5, 0, "-2.0"},
        {359.99999999, 6, "360.0"},        // rounding comes last (--help says so)
        {0.125, 2, "0.12"},                // 0.125 is exact: to even
        {0.1, 17, "0.10000000000000001"},  // the double's own digits, to 17 places
        {-1e-300, 17, "0.0"},
    };
    for (const Case& c : cases) {
        EXPECT_EQ(writtenRounded(c.value, c.decimals), std::string("{\"x\":") + c.text + "}")
            << c.value << " to " << c.decimals;
    }
    // The widest double fits: all 309 digits, then the point and the places.
    EXPECT_EQ(writtenRounded(-1.7976931348623157e308, 17).size(),
              std::string("{\"x\":-}").size() + 309 + std::string(".0").size());
    EXPECT_EQ(writtenRounded(std::numeric_limits<double>::infinity(), 3), "{\"x\":null}");
}

TEST(RotationDigits, WithoutDigitsNumbersReadBackExactly) {
    EXPECT_EQ(writtenRounded(7.0167092985348752e-15, std::nullopt),
              "{\"x\":7.016709298534875e-15}");
    EXPECT_EQ(writtenRounded(180.0, std::nullopt), "{\"x\":180.0}");
    EXPECT_EQ(writtenRounded(-0.0, std::nullopt), "{\"x\":0.0}");
}

// The learner's case: Unity's (180, 0, 180) is (0, 180, 0), exactly (quarter turns in degrees
// are exact quaternions), while (30, 0, 0) shows the noise of the arithmetic until rounded.
TEST(RotationDigits, RoundsEveryTargetsNumbers) {
    const std::string noisy = R"({"id": 1, "from": "unity", "value": [30, 0, 0], "to": ["unity"]})";
    EXPECT_EQ(sg::tool::answerRotationRequest(noisy).json,
              R"({"id":1,"unity":[30.000000000000004,0.0,0.0]})");
    EXPECT_EQ(sg::tool::answerRotationRequest(noisy, 6).json, R"({"id":1,"unity":[30.0,0.0,0.0]})");
    const std::string request =
        R"({"id": 0.123456789, "from": "unity", "value": [180, 0, 180], "to": ["unity", "quat",)"
        R"( "matrix", "axis_angle", "rotvec", "euler:XYZ:intrinsic:rad"]})";
    const sg::tool::RotationResponse exact = sg::tool::answerRotationRequest(request);
    EXPECT_NE(exact.json.find(R"("unity":[0.0,180.0,0.0],"quat":[0.0,-1.0,0.0,0.0])"),
              std::string::npos)
        << exact.json;
    const sg::tool::RotationResponse rounded = sg::tool::answerRotationRequest(request, 4);
    EXPECT_FALSE(rounded.failed);
    EXPECT_EQ(rounded.json,
              R"({"id":0.123456789,"unity":[0.0,180.0,0.0],"quat":[0.0,-1.0,0.0,0.0],)"
              R"("matrix":[[-1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,0.0,-1.0]],)"
              R"("axis_angle":{"axis":[0.0,-1.0,0.0],"angle":3.1416},"rotvec":[0.0,-3.1416,0.0],)"
              R"("euler:XYZ:intrinsic:rad":[3.1416,0.0,3.1416]})");
}

}  // namespace
