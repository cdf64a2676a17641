// gltf_export/gltf_file.hpp: reading back what the glTF writer wrote, independently of the
// engine's importer: the GLB container split by hand, a data URI decoded by hand, and typed
// reads of accessors. Failures are gtest failures (ADD_FAILURE), so a test keeps going and says
// what was wrong.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace sg::test {

struct GltfFile {
    nlohmann::json json;
    std::vector<std::uint8_t> bin;  // the buffer's bytes (GLB BIN chunk or decoded data URI)
};

inline std::uint32_t readU32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
    std::uint32_t v = 0;
    if (at + 4 <= bytes.size())
        std::memcpy(&v, bytes.data() + at, 4);
    return v;
}

inline std::vector<std::uint8_t> decodeBase64(std::string_view text) {
    std::vector<std::uint8_t> out;
    std::uint32_t bits = 0;
    int count = 0;
    for (char c : text) {
        int v = -1;
        if (c >= 'A' && c <= 'Z')
            v = c - 'A';
        else if (c >= 'a' && c <= 'z')
            v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
            v = c - '0' + 52;
        else if (c == '+')
            v = 62;
        else if (c == '/')
            v = 63;
        else if (c == '=')
            break;
        else {
            ADD_FAILURE() << "not base64: '" << c << "'";
            return out;
        }
        bits = bits << 6 | std::uint32_t(v);
        if (++count == 4) {
            out.push_back(std::uint8_t(bits >> 16));
            out.push_back(std::uint8_t(bits >> 8));
            out.push_back(std::uint8_t(bits));
            bits = 0;
            count = 0;
        }
    }
    if (count == 3) {
        out.push_back(std::uint8_t(bits >> 10));
        out.push_back(std::uint8_t(bits >> 2));
    } else if (count == 2) {
        out.push_back(std::uint8_t(bits >> 4));
    }
    return out;
}

// A .glb by its header and chunks, or .gltf text with an embedded data URI.
inline GltfFile parseGltfBytes(const std::vector<std::uint8_t>& bytes) {
    GltfFile file;
    if (bytes.size() >= 4 && readU32(bytes, 0) == 0x46546C67) {
        EXPECT_EQ(readU32(bytes, 4), 2u) << "GLB version";
        EXPECT_EQ(readU32(bytes, 8), bytes.size()) << "GLB length";
        const std::uint32_t jsonLength = readU32(bytes, 12);
        EXPECT_EQ(readU32(bytes, 16), 0x4E4F534Au) << "first chunk is JSON";
        EXPECT_EQ(jsonLength % 4, 0u) << "JSON chunk padded to 4";
        EXPECT_LE(20 + std::size_t(jsonLength), bytes.size());
        file.json = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
        const std::size_t binAt = 20 + std::size_t(jsonLength);
        if (binAt < bytes.size()) {
            const std::uint32_t binLength = readU32(bytes, binAt);
            EXPECT_EQ(readU32(bytes, binAt + 4), 0x004E4942u) << "second chunk is BIN";
            EXPECT_EQ(binLength % 4, 0u) << "BIN chunk padded to 4";
            EXPECT_EQ(binAt + 8 + binLength, bytes.size()) << "BIN chunk ends the file";
            file.bin.assign(bytes.begin() + std::ptrdiff_t(binAt + 8), bytes.end());
        }
        return file;
    }
    file.json = nlohmann::json::parse(bytes.begin(), bytes.end());
    if (file.json.contains("buffers")) {
        const std::string uri = file.json["buffers"][0].value("uri", "");
        const std::string prefix = "data:application/octet-stream;base64,";
        EXPECT_EQ(uri.substr(0, prefix.size()), prefix);
        file.bin = decodeBase64(std::string_view(uri).substr(prefix.size()));
    }
    return file;
}

// The accessor's elements as floats (float accessors only), `components` per element.
inline std::vector<float> readFloats(const GltfFile& file, int accessorIndex) {
    const nlohmann::json& accessor = file.json.at("accessors").at(accessorIndex);
    EXPECT_EQ(accessor.at("componentType"), 5126);
    const nlohmann::json& view =
        file.json.at("bufferViews").at(accessor.at("bufferView").get<int>());
    const std::size_t offset = view.value("byteOffset", 0) + accessor.value("byteOffset", 0);
    const std::size_t length = view.at("byteLength");
    std::vector<float> out(length / 4);
    if (offset + length <= file.bin.size() && !out.empty())
        std::memcpy(out.data(), file.bin.data() + offset, length);
    return out;
}

}  // namespace sg::test
