// The warning for a glTF file whose scene has more lights than the renderer draws
// (sg::kMaxFrameLights), from the import and from validateGltf() (`sg validate`) alike, at the
// scene that holds them. A black key light takes no slot and is not counted.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gltf_test_support.hpp"

namespace sg {
namespace {

using test::GltfBuilder;
using Lines = std::vector<std::string>;

// A scene of `points` point lights, after a directional light of intensity `key` when it is set.
GltfBuilder lamps(int points, double key = -1.0) {
    GltfBuilder b;
    nlohmann::json list = nlohmann::json::array();
    if (key >= 0.0)
        list.push_back({{"type", "directional"}, {"intensity", key}});
    list.push_back({{"type", "point"}});
    b.doc["extensionsUsed"] = {"KHR_lights_punctual"};
    b.doc["extensions"] = {{"KHR_lights_punctual", {{"lights", list}}}};
    if (key >= 0.0)
        b.addRoot(b.addNode({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}}));
    const int point = key >= 0.0 ? 1 : 0;
    for (int i = 0; i < points; ++i) {
        b.addRoot(b.addNode({{"name", "P" + std::to_string(i)},
                             {"extensions", {{"KHR_lights_punctual", {{"light", point}}}}}}));
    }
    return b;
}

const std::string kOneTooMany =
    "test.gltf: /scenes/0: the scene has 257 lights; the renderer draws at most 256, so it will "
    "not render";

struct LightLimitCase {
    const char* name;
    GltfBuilder file;
    Lines warnings;
};

const std::vector<LightLimitCase>& lightLimitCases() {
    static const std::vector<LightLimitCase> list = {
        {"Points256", lamps(256), {}},           {"Points257", lamps(257), {kOneTooMany}},
        {"KeyAnd255", lamps(255, 1.0), {}},      {"KeyAnd256", lamps(256, 1.0), {kOneTooMany}},
        {"BlackKeyAnd256", lamps(256, 0.0), {}}, {"Points12", lamps(12), {}},
    };
    return list;
}

class GltfLightLimit : public testing::TestWithParam<std::size_t> {};

TEST_P(GltfLightLimit, ImportWarns) {
    const LightLimitCase& c = lightLimitCases()[GetParam()];
    Lines warnings;
    test::load(c.file, &warnings);
    EXPECT_EQ(warnings, c.warnings);
}

TEST_P(GltfLightLimit, ValidateWarns) {
    const LightLimitCase& c = lightLimitCases()[GetParam()];
    const std::string text = c.file.gltf();
    const GltfReport r = validateGltfFromMemory(
        {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, "test.gltf", {});
    EXPECT_TRUE(r.loads());
    EXPECT_EQ(r.warnings, c.warnings);
}

INSTANTIATE_TEST_SUITE_P(Cases, GltfLightLimit,
                         testing::Range<std::size_t>(0, lightLimitCases().size()),
                         [](const auto& info) { return lightLimitCases()[info.param].name; });

}  // namespace
}  // namespace sg
