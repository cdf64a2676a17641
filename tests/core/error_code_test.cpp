// The table of error codes (sg/core/error.hpp): each code's number, name and one-line meaning.
// The numbers are part of the CLI output, so a row added anywhere but at the end shows here.
#include <gtest/gtest.h>

#include <iterator>
#include <string_view>

#include "sg/core/error.hpp"

namespace sg {
namespace {

struct ErrorCodeRow {
    ErrorCode code;
    int number;
    std::string_view name;
    std::string_view description;
};

constexpr ErrorCodeRow kErrorCodes[] = {
    {ErrorCode::InvalidArgument, 0, "InvalidArgument", "invalid argument"},
    {ErrorCode::NonFinite, 1, "NonFinite", "value is NaN or infinite"},
    {ErrorCode::ZeroVector, 2, "ZeroVector", "zero-length vector"},
    {ErrorCode::StaleHandle, 3, "StaleHandle",
     "handle refers to a destroyed or never-created node"},
    {ErrorCode::HierarchyCycle, 4, "HierarchyCycle", "reparenting would create a cycle"},
    {ErrorCode::NotFound, 5, "NotFound", "no such object"},
    {ErrorCode::OutOfRange, 6, "OutOfRange", "index out of range"},
    {ErrorCode::NotDecomposable, 7, "NotDecomposable",
     "matrix is not a translation-rotation-scale"},
    {ErrorCode::ParseError, 8, "ParseError", "malformed input"},
    {ErrorCode::IoError, 9, "IoError", "file could not be read or written"},
    {ErrorCode::Unsupported, 10, "Unsupported", "feature not supported"},
};

TEST(ErrorCode, EachCodeHasItsNumberNameAndDescription) {
#define SG_COUNT_CODE(name, text) +1
    constexpr std::size_t kCodes = 0 SG_ERROR_CODES(SG_COUNT_CODE);
#undef SG_COUNT_CODE
    EXPECT_EQ(std::size(kErrorCodes), kCodes) << "a code missing from the table above";
    for (const ErrorCodeRow& row : kErrorCodes) {
        SCOPED_TRACE(row.name);
        EXPECT_EQ(static_cast<int>(row.code), row.number);
        EXPECT_EQ(errorCodeName(row.code), row.name);
        EXPECT_EQ(errorCodeDescription(row.code), row.description);
    }
}

// A number past the table (read from elsewhere, say) still gets words, not undefined behaviour.
TEST(ErrorCode, ANumberPastTheTableIsUnknown) {
    const auto past = static_cast<ErrorCode>(std::size(kErrorCodes));
    EXPECT_EQ(errorCodeName(past), "Unknown");
    EXPECT_EQ(errorCodeDescription(past), "unknown error");
}

}  // namespace
}  // namespace sg
