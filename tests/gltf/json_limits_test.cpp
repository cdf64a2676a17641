// What a small glTF could otherwise make the importer hold without bound, before tinygltf sees
// it: the values tinygltf keeps as tinygltf::Value (extras and extensions), and the bytes read
// through the URIs of buffers and images, each reference on its own (a file named by many).
// The values of every kind in all are the JSON reader's limit (tests/io/json_reader_test.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gltf_test_support.hpp"
#include "io/gltf_extras_values.hpp"
#include "support/temp_folder.hpp"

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
    EXPECT_EQ(kMaxGltfUriBytes, std::uint64_t(2) * kMaxGltfFileBytes);
}

// A folder holding `model.gltf` (`text`) and a 1 GiB `big.bin` of zeros, sparse: the URIs'
// total is checked from the files' sizes before anything is read, so the test reads nothing.
std::filesystem::path modelNextToBigFile(const TempFolder& dir, const std::string& text) {
    std::ofstream(dir / "big.bin").put('\0');
    std::filesystem::resize_file(dir / "big.bin", kMaxGltfFileBytes);
    std::ofstream(dir / "model.gltf") << text;
    return dir / "model.gltf";
}

std::string importError(const std::filesystem::path& path) {
    try {
        importGltf(path);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// Each URI counts what it reads, a file named twice twice and a data URI its decoded bytes; the
// one that goes past the total is refused, in the order tinygltf would read them (buffers, then
// images), and not each after it too.
TEST(GltfJsonLimits, UriBytesCountEachReference) {
    const TempFolder dir;
    const std::string big = R"({"uri": "big.bin", "byteLength": 1073741824})";
    const std::filesystem::path buffers = modelNextToBigFile(
        dir,
        R"({"asset": {"version": "2.0"}, "buffers": [)" + big +
            R"(, {"uri": "data:application/octet-stream;base64,AAAAAA==", "byteLength": 4}, )" +
            big + R"(], "images": [{"uri": "big.bin"}]})");
    const std::string message =
        buffers.string() +
        ": /buffers/2/uri: 'big.bin' (1073741824 bytes) brings the bytes read through "
        "the URIs of buffers and images to 2147483652, more than the limit of 2147483648 (a file "
        "is read once for each URI that names it)";
    EXPECT_EQ(importError(buffers), message);
    EXPECT_EQ(validateGltf(buffers).errors, std::vector<std::string>{message});
}

TEST(GltfJsonLimits, ImageUrisCountAfterTheBuffers) {
    const TempFolder dir;
    const std::string big = R"({"uri": "big.bin", "byteLength": 1073741824})";
    const std::filesystem::path images =
        modelNextToBigFile(dir, R"({"asset": {"version": "2.0"}, "buffers": [)" + big + ", " + big +
                                    R"(], "images": [{"uri": "data:image/png;base64,AAAA"}]})");
    EXPECT_EQ(validateGltf(images).errors,
              std::vector<std::string>{
                  images.string() +
                  ": /images/0/uri: the data URI (3 bytes decoded) brings the bytes "
                  "read through the URIs of buffers and images to 2147483651, more than the "
                  "limit of 2147483648 (a file is read once for each URI that names it)"});
}

}  // namespace
}  // namespace sg::test
