// tests/gltf/gltf_test_support.hpp: loading GltfBuilder documents, the validation tests' base
// document, and comparing matrices.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gltf_builder.hpp"
#include "sg/core/error.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/io/image.hpp"

namespace sg::test {

inline Scene loadText(const std::string& text, std::vector<std::string>* warnings = nullptr,
                      GltfSceneChoice scene = {}) {
    GltfImportOptions options;
    options.warnings = warnings;
    options.scene = std::move(scene);
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(text.data());
    return importGltfFromMemory({bytes, text.size()}, "test.gltf", {}, options);
}

inline Scene load(const GltfBuilder& builder, std::vector<std::string>* warnings = nullptr,
                  GltfSceneChoice scene = {}) {
    return loadText(builder.gltf(), warnings, std::move(scene));
}

// The message of the sg::Error the load throws ("" when it loads).
inline std::string loadError(const std::string& text) {
    try {
        loadText(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// The validation tests' valid document, which each case breaks.
// Nodes: 0 "Root" (children 1) with the mesh and the skin, 1 "Child"; mesh 0 one indexed
// triangle (accessors 0 positions, 1 u16 indices, 2 inverse bind matrices), an animation with
// sampler input accessor 3 and output accessor 4, a camera, a PNG image, a light.
inline GltfBuilder base() {
    GltfBuilder b;
    const int positions = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
    const int indices = b.addAccessor(std::vector<std::uint16_t>{0, 1, 2}, "SCALAR");
    std::vector<float> identity(16, 0.0f);
    identity[0] = identity[5] = identity[10] = identity[15] = 1.0f;
    const int ibm = b.addAccessor(identity, "MAT4");
    const int times = b.addAccessor(std::vector<float>{0, 1}, "SCALAR");
    const int values = b.addAccessor(std::vector<float>{0, 0, 0, 1, 0, 0}, "VEC3");
    const int mesh = b.addMesh({{"POSITION", positions}}, indices);
    const int child = b.addNode({{"name", "Child"}});
    const int root =
        b.addNode({{"name", "Root"}, {"mesh", mesh}, {"skin", 0}, {"children", {child}}});
    b.doc["nodes"][0]["translation"] = {0, 1, 0};
    b.addRoot(root);
    b.doc["skins"] = {{{"joints", {child}}, {"inverseBindMatrices", ibm}}};
    b.doc["animations"] = {
        {{"samplers", {{{"input", times}, {"output", values}}}},
         {"channels", {{{"sampler", 0}, {"target", {{"node", child}, {"path", "translation"}}}}}}}};
    b.doc["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 1}, {"znear", 0.1}}}}};
    const std::vector<std::uint8_t> png = encodePng(makeImage(1, 1, {1, 2, 3, 255}));
    b.doc["images"] = {
        {{"bufferView", b.addView(png.data(), png.size())}, {"mimeType", "image/png"}}};
    b.doc["textures"] = {{{"source", 0}}};
    b.doc["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
    b.doc["meshes"][0]["primitives"][0]["material"] = 0;
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", {{{"type", "point"}}}}}}};
    b.doc["nodes"][1]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
    return b;
}

// The imported geometry of the mesh at `path`, primitive `primitive`.
inline const MeshData& primitiveGeometry(Scene& scene, const std::string& path,
                                         std::size_t primitive = 0) {
    const MeshComponent* mesh = scene.meshes().find(scene.find(path).handle());
    EXPECT_NE(mesh, nullptr) << path;
    return *mesh->asset->primitives.at(primitive).geometry;
}

// Overwrites bytes of the binary buffer at a bufferView's start.
inline void poke(GltfBuilder& b, int view, std::vector<std::uint8_t> bytes) {
    const std::size_t at = b.doc["bufferViews"][view]["byteOffset"].get<std::size_t>();
    std::copy(bytes.begin(), bytes.end(), b.bin.begin() + std::ptrdiff_t(at));
}

// Overwrites the float `index` of a bufferView.
inline void setFloat(GltfBuilder& b, int view, std::size_t index, float value) {
    const std::size_t at = b.doc["bufferViews"][view]["byteOffset"].get<std::size_t>();
    std::memcpy(b.bin.data() + at + 4 * index, &value, 4);
}

inline ::testing::AssertionResult matricesNear(const glm::mat4& expected, const glm::mat4& actual,
                                               float tolerance = 1e-5f) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (std::abs(expected[c][r] - actual[c][r]) > tolerance) {
                return ::testing::AssertionFailure()
                       << "entry [" << c << "][" << r << "]: expected " << expected[c][r]
                       << ", got " << actual[c][r];
            }
        }
    }
    return ::testing::AssertionSuccess();
}

// A row of the tables of documents that must not load: base() changed by `mutate` fails to
// import with "test.gltf: " + message, which is also the first error validateGltf() reports.
// The tests are in validation_test.cpp; a table elsewhere instantiates them for its rows.
struct GltfRuleCase {
    const char* name;
    std::function<void(GltfBuilder&)> mutate;
    const char* message;  // after "test.gltf: "
};
class GltfRule : public ::testing::TestWithParam<GltfRuleCase> {};
inline std::string ruleName(const ::testing::TestParamInfo<GltfRuleCase>& info) {
    return info.param.name;
}

}  // namespace sg::test
