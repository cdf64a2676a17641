// The JSON reader scene files and glTF share (io/json_reader.hpp): its limits, each refused at
// the place it is passed, while the text is read.
#include <gtest/gtest.h>

#include <string>

#include "io/json_reader.hpp"
#include "sg/core/error.hpp"

namespace sg {
namespace {

std::string readError(const std::string& text, const json::DocumentLimits& limits) {
    try {
        json::parseJsonDocument(text, "t.json", limits);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// Arrays and objects are counted as they open, the document's own included: the count bounds
// the memory a small text can ask for (`{}` is 3 bytes, and each costs far more to hold).
TEST(JsonReader, CountsArraysAndObjectsAgainstTheirLimit) {
    const json::DocumentLimits three{1000, 10, 3};
    EXPECT_EQ(readError(R"({"a": [{}], "b": 1})", three), "");
    EXPECT_EQ(readError(R"({"a": [{}, {}]})", three),
              "t.json: /a/1: more arrays and objects than the limit of 3");
    EXPECT_EQ(readError(R"([[], [], []])", three),
              "t.json: /2: more arrays and objects than the limit of 3");
    EXPECT_EQ(readError(R"({"a": [{}, {}]})", {1000, 10}), "");  // no limit by default
}

// Values of every kind are counted as they are read (a container as it opens), the document's
// own included: a number is 2 bytes of text ("0,") and far more to hold.
TEST(JsonReader, CountsEveryValueAgainstTheLimit) {
    json::DocumentLimits four{1000, 10};
    four.maxValues = 4;
    EXPECT_EQ(readError(R"([1, "a", null])", four), "");
    EXPECT_EQ(readError(R"({"a": {"b": true, "c": 2}})", four), "");
    EXPECT_EQ(readError(R"({"a": {"b": true, "c": 2, "d": 3}})", four),
              "t.json: /a/d: more values (numbers, strings, booleans, nulls, arrays and objects) "
              "than the limit of 4");
    EXPECT_EQ(readError(R"([1, [true], null])", four),
              "t.json: /2: more values (numbers, strings, booleans, nulls, arrays and objects) "
              "than the limit of 4");
    EXPECT_EQ(readError(R"([1, 2, [], {}])", four),
              "t.json: /3: more values (numbers, strings, booleans, nulls, arrays and objects) "
              "than the limit of 4");
}

}  // namespace
}  // namespace sg
