// The bytes around the JSON: the GLB magic (a damaged one, or a .glb that is no GLB, is named as
// such, not as invalid JSON at its first byte) and NUL bytes in the JSON text of a .gltf or of a
// GLB's JSON chunk, where the JSON parser would otherwise stop as if the text ended there. Each
// file ends the run at once: the import's error is the report's only one.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "gltf_test_support.hpp"

namespace sg::test {
namespace {

using Bytes = std::vector<std::uint8_t>;

const std::string kMinimal = R"({"asset":{"version":"2.0"}})";

Bytes bytesOf(const std::string& text) {
    return {text.begin(), text.end()};
}

// A GLB of one JSON chunk holding `json` as it is (padded with spaces to 4 bytes).
Bytes glbOf(std::string json) {
    json.resize((json.size() + 3) / 4 * 4, ' ');
    Bytes out;
    const auto u32 = [&](std::uint32_t v) {
        for (int shift = 0; shift < 32; shift += 8)
            out.push_back(std::uint8_t(v >> shift));
    };
    u32(0x46546C67);  // "glTF"
    u32(2);
    u32(std::uint32_t(12 + 8 + json.size()));
    u32(std::uint32_t(json.size()));
    u32(0x4E4F534A);  // "JSON"
    out.insert(out.end(), json.begin(), json.end());
    return out;
}

Bytes withMagic(Bytes bytes, const std::string& magic) {
    std::copy(magic.begin(), magic.end(), bytes.begin());
    return bytes;
}

struct ContainerCase {
    const char* name;
    std::function<Bytes()> bytes;
    const char* source;
    std::string message;  // the whole error, source included
};

const std::string kNul = "NUL byte, which JSON does not allow (in a string, write \\u0000)";

const ContainerCase kContainerCases[] = {
    {"DamagedGlbMagic", [] { return withMagic(glbOf(kMinimal), "gLTF"); }, "test.glb",
     "test.glb: (root): GLB: magic 'gLTF' is not 'glTF'"},
    {"DamagedGlbMagicUnderAnotherName", [] { return withMagic(glbOf(kMinimal), "gLTF"); },
     "test.gltf",
     "test.gltf: (root): GLB: magic 'gLTF' is not 'glTF' (nor is the file JSON text, which starts "
     "with '{')"},
    {"UnprintableGlbMagic",
     [] { return withMagic(glbOf(kMinimal), std::string("\0\x01\xff\x7f", 4)); }, "test.glb",
     "test.glb: (root): GLB: magic '\\x00\\x01\\xff\\x7f' is not 'glTF'"},
    // A .glb must be a GLB, even when it holds glTF text.
    {"JsonTextNamedGlb", [] { return bytesOf(kMinimal); }, "test.glb",
     "test.glb: (root): GLB: magic '{\"as' is not 'glTF'"},
    {"ShortGlb", [] { return bytesOf("gl"); }, "test.glb",
     "test.glb: (root): GLB: file of 2 bytes is shorter than the 12-byte header"},
    {"ShortGarbage", [] { return bytesOf("gl"); }, "test.gltf",
     "test.gltf: (root): GLB: magic 'gl' is not 'glTF' (nor is the file JSON text, which starts "
     "with '{')"},
    // NUL bytes: the reproducer of the report (a document, a NUL, then anything).
    {"NulAfterTheDocument", [] { return bytesOf(kMinimal + std::string("\0garbage{{{", 11)); },
     "test.gltf", "test.gltf: (root): invalid JSON at line 1, column 28: " + kNul},
    {"NulInsideTheDocument",
     [] { return bytesOf(std::string(R"({"asset":{"version":"2.0"},"nodes":[)") + '\0' + "]}"); },
     "test.gltf", "test.gltf: /nodes: invalid JSON at line 1, column 37: " + kNul},
    {"NulOnALaterLine",
     [] {
         return bytesOf("{\n  \"asset\": {\"version\": \"2.0\"}\n}\n\n  " + std::string(1, '\0'));
     },
     "test.gltf", "test.gltf: (root): invalid JSON at line 5, column 3: " + kNul},
    {"NulInAGlbJsonChunk", [] { return glbOf(kMinimal + std::string("\0\0\0\0", 4)); }, "test.glb",
     "test.glb: (root): invalid JSON at line 1, column 28: " + kNul},
};

class GltfBytesRule : public ::testing::TestWithParam<ContainerCase> {};

TEST_P(GltfBytesRule, IsRefusedWithItsMessage) {
    const ContainerCase& c = GetParam();
    const Bytes bytes = c.bytes();
    std::string error;
    try {
        importGltfFromMemory(bytes, c.source);
    } catch (const Error& e) {
        error = e.what();
    }
    EXPECT_EQ(error, c.message);
    EXPECT_EQ(validateGltfFromMemory(bytes, c.source).errors, std::vector<std::string>{c.message});
}

INSTANTIATE_TEST_SUITE_P(Files, GltfBytesRule, ::testing::ValuesIn(kContainerCases),
                         [](const auto& info) { return std::string(info.param.name); });

// What the checks above must not refuse: white space before the text, a GLB of any name, and a
// NUL written as the escape JSON has for it.
TEST(GltfContainerBytes, WellFormedFilesLoad) {
    const auto loads = [](const Bytes& bytes, const char* source) {
        try {
            importGltfFromMemory(bytes, source);
            return std::string();
        } catch (const Error& e) {
            return std::string(e.what());
        }
    };
    EXPECT_EQ(loads(bytesOf(" \r\n\t" + kMinimal), "test.gltf"), "");
    EXPECT_EQ(loads(glbOf(kMinimal), "test.glb"), "");
    EXPECT_EQ(loads(glbOf(kMinimal), "test.gltf"), "");
    EXPECT_EQ(loads(base().glb(), "model.GLB"), "");
    EXPECT_EQ(loads(bytesOf(R"({"asset":{"version":"2.0","generator":"a\u0000b"}})"), "test.gltf"),
              "");
}

}  // namespace
}  // namespace sg::test
