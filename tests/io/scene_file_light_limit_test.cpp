// The loader's warning for a scene file with more lights than the renderer draws
// (sg::kMaxFrameLights): counted as render() counts them, a black key light not, glTF models'
// lights too. The file still loads; only rendering it fails.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/scene/frame_lights.hpp"
#include "support/scene_file_errors.hpp"

namespace sg {
namespace {

// `count` nodes with a directional light, the first of intensity `keyIntensity`; `model` adds a
// node placing that glTF file of tests/data/gltf.
std::string lightNodes(int count, double keyIntensity = 1.0, const std::string& model = "") {
    std::string nodes = "[";
    for (int i = 0; i < count; ++i) {
        nodes += (i ? ", " : "") + std::string(R"({"name": "L)") + std::to_string(i) +
                 R"(", "light": {"intensity": )" + std::to_string(i == 0 ? keyIntensity : 1.0) +
                 "}}";
    }
    if (!model.empty())
        nodes += std::string(count ? ", " : "") + R"({"name": "M", "model": ")" + model + "\"}";
    return test::sceneFileWithNodes(nodes + "]");
}

struct LightLimitCase {
    const char* name;
    std::string json;
    std::vector<std::string> warnings;
};

const std::string kOneTooMany =
    "test.json: /nodes: the scene has 257 lights; the renderer draws at most 256, so it will not "
    "render";

const std::vector<LightLimitCase> kLightLimitCases = {
    {"Twelve", lightNodes(12), {}},
    {"All256", lightNodes(256), {}},
    {"OneMore", lightNodes(257), {kOneTooMany}},
    {"OneMoreWithABlackKey", lightNodes(257, 0.0), {}},
    {"TwoMoreWithABlackKey", lightNodes(258, 0.0), {kOneTooMany}},
    {"Light255AndAModelLamp", lightNodes(255, 1.0, "pbr_scene.gltf"), {}},
    {"Light256AndAModelLamp", lightNodes(256, 1.0, "pbr_scene.gltf"), {kOneTooMany}},
};

class SceneFileLightLimit : public testing::TestWithParam<LightLimitCase> {};

TEST_P(SceneFileLightLimit, WarnsPastTheRenderersLimit) {
    const LightLimitCase& c = GetParam();
    SceneFileOptions options;
    options.modelFolder = SG_GLTF_DATA_DIR;
    std::vector<std::string> warnings;
    options.warnings = &warnings;
    parseSceneFile(c.json, "test.json", BehaviourRegistry::withBuiltins(), options);
    EXPECT_EQ(warnings, c.warnings);
}

INSTANTIATE_TEST_SUITE_P(Cases, SceneFileLightLimit, testing::ValuesIn(kLightLimitCases),
                         [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace sg
