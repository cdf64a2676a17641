// tests/gltf/gltf_test_support.hpp: loading GltfBuilder documents and comparing matrices.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gltf_builder.hpp"
#include "sg/core/error.hpp"
#include "sg/io/gltf_import.hpp"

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

}  // namespace sg::test
