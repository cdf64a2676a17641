// What a small glTF could otherwise make the importer hold without bound, before tinygltf sees
// it: the values tinygltf keeps as tinygltf::Value (extras and extensions).
// The values of every kind in all are the JSON reader's limit (tests/io/json_reader_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "gltf_test_support.hpp"
#include "io/gltf_extras_values.hpp"

namespace sg::test {
namespace {

using nlohmann::ordered_json;

std::string extrasError(const std::string& text, std::size_t limit) {
    gltf::Context context;
    context.source = "t.gltf";
    try {
        gltf::checkExtrasValues(ordered_json::parse(text), limit, context);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// Every value under an "extras" or "extensions" key at any level, the key's own value and
// containers included, in file order; a key of that name inside one is not counted twice, and
// other keys are not counted at all.
TEST(GltfJsonLimits, ExtrasAndExtensionsValuesAreCountedAtAnyLevel) {
    const std::string text = R"({"asset": {"version": "2.0", "extras": [1, 2]}, "other": [1, 2, 3],
        "nodes": [{"name": "a", "extensions": {"X": {"a": [true, null]}}}]})";
    EXPECT_EQ(extrasError(text, 8), "");
    EXPECT_EQ(extrasError(text, 5),
              "t.gltf: /nodes/0/extensions/X/a: more values in extras and extensions than the "
              "limit of 5 (tinygltf keeps each as a tinygltf::Value)");
    EXPECT_EQ(extrasError(text, 2),
              "t.gltf: /asset/extras/1: more values in extras and extensions than the limit of 2 "
              "(tinygltf keeps each as a tinygltf::Value)");
    const std::string nested = R"({"extras": {"extensions": {"extras": [0]}}})";
    EXPECT_EQ(extrasError(nested, 4), "");
    EXPECT_EQ(extrasError(nested, 3),
              "t.gltf: /extras/extensions/extras/0: more values in extras and extensions than the "
              "limit of 3 (tinygltf keeps each as a tinygltf::Value)");
}

// The importer's limits are the documented ones, and the values' cap leaves room for the
// containers' (each container is a value too).
TEST(GltfJsonLimits, ValueCapsAreTheDocumentedOnes) {
    EXPECT_EQ(kMaxGltfJsonValues, std::size_t(1) << 24);
    EXPECT_EQ(kMaxGltfExtrasValues, std::size_t(1) << 22);
    EXPECT_GT(kMaxGltfJsonValues, kMaxGltfJsonContainers);
}

}  // namespace
}  // namespace sg::test
