// Scene files that place glTF models ("model") and change nodes inside them ("attach"): the model's
// nodes under the scene file's node, behaviours and transform overrides inside models, references
// into models, every error with its message, and the asset scene assets/scenes/gltf_model.json.
// The models are hand-written files in tests/data/gltf (arm.gltf, broken.gltf, warns.gltf).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/matrix_transform.hpp>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/behaviours/orbit.hpp"
#include "sg/behaviours/spinner.hpp"
#include "sg/core/error.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/scene/mesh.hpp"
#include "sg/scene/simulation.hpp"
#include "support/expect_error.hpp"
#include "support/scene_file_errors.hpp"
#include "support/temp_folder.hpp"

namespace sg {
namespace {

const std::string kDir = SG_GLTF_DATA_DIR;

std::string withNodes(const std::string& nodes, const std::string& more = "") {
    return test::sceneFileWithNodes(nodes, more);
}

// As loadSceneFile() would read a "test.json" in tests/data/gltf.
Scene parse(const std::string& text, std::vector<std::string>* warnings = nullptr) {
    SceneFileOptions options;
    options.modelFolder = kDir;
    options.warnings = warnings;
    return parseSceneFile(text, "test.json", BehaviourRegistry::withBuiltins(), options);
}

std::string errorOf(const std::string& text) {
    return test::parseErrorOf([&] { parse(text); });
}

struct Case {
    const char* name;
    std::string json;
    std::string message;  // without the leading "test.json: "; {dir} is tests/data/gltf
};

const std::string kArm = R"([{"name": "A", "model": "arm.gltf"}])";

// clang-format off
const std::vector<Case> kCases = {
    // The model's path.
    {"MissingModelFile", withNodes(R"([{"name": "A", "model": "nope.gltf"}])"), "/nodes/0/model: 'nope.gltf': no such file (looked for '{dir}/nope.gltf')"},
    {"ParentFolder", withNodes(R"([{"name": "A", "model": "../gltf/arm.gltf"}])"),
     "/nodes/0/model: '../gltf/arm.gltf': '..' is not allowed: a model must stay inside the scene file's folder"},
    {"ParentFolderInside", withNodes(R"([{"name": "A", "model": "x/../arm.gltf"}])"),
     "/nodes/0/model: 'x/../arm.gltf': '..' is not allowed: a model must stay inside the scene file's folder"},
    {"AbsolutePath", withNodes(R"([{"name": "A", "model": "/tmp/arm.gltf"}])"),
     "/nodes/0/model: '/tmp/arm.gltf': absolute paths are not allowed: a model is relative to the scene file's folder"},
    {"Uri", withNodes(R"([{"name": "A", "model": "https://example.com/arm.gltf"}])"),
     "/nodes/0/model: 'https://example.com/arm.gltf': only relative file paths are allowed"},
    {"EmptyPath", withNodes(R"([{"name": "A", "model": ""}])"),
     "/nodes/0/model: empty path: give a .gltf or .glb file relative to the scene file's folder"},
    {"NotGltf", withNodes(R"([{"name": "A", "model": "arm_scene.json"}])"), "/nodes/0/model: 'arm_scene.json': expected a .gltf or .glb file"},
    {"ModelNotString", withNodes(R"([{"name": "A", "model": 1}])"), "/nodes/0/model: expected a string, got a number"},
    // Inside the glTF: the scene file's pointer, then the glTF's own message.
    {"BadGltf", withNodes(R"([{"name": "A", "children": [{"name": "B", "model": "broken.gltf"}]}])"),
     "/nodes/0/children/0/model: {dir}/broken.gltf: /nodes/0/children/0: node 5 does not exist (there are 1)"},
    {"UnknownSceneName", withNodes(R"([{"name": "A", "model": "arm.gltf", "scene": "Nope"}])"),
     "/nodes/0/model: {dir}/arm.gltf: /scenes: no scene named 'Nope' (scenes: 0 'Main', 1 'Other')"},
    {"SceneIndexPastEnd", withNodes(R"([{"name": "A", "model": "arm.gltf", "scene": 2}])"),
     "/nodes/0/model: {dir}/arm.gltf: /scenes: no scene 2 (there are 2)"},
    {"SceneNegative", withNodes(R"([{"name": "A", "model": "arm.gltf", "scene": -1}])"), "/nodes/0/scene: scene index -1 is negative"},
    {"SceneBoolean", withNodes(R"([{"name": "A", "model": "arm.gltf", "scene": true}])"),
     "/nodes/0/scene: expected a scene index (a whole number) or name (a string), got a boolean"},
    {"SceneWithoutModel", withNodes(R"([{"name": "A", "scene": 0}])"),
     "/nodes/0/scene: chooses a scene of the node's \"model\", and the node has none"},
    {"ChildNamedLikeModelNode", withNodes(R"([{"name": "A", "model": "arm.gltf", "children": [{"name": "Base"}]}])"),
     "/nodes/0/children/0/name: the model of 'A' has a node named 'Base' there already; sibling names must differ so that paths are unique (to change a node of a model, use \"attach\")"},
    // Attachments.
    {"AttachPathNotFound", withNodes(kArm, R"(, "attach": [{"path": "A/Base/Arn", "behaviours": []}])"),
     "/attach/0/path: no node at path 'A/Base/Arn'"},
    {"AttachWithoutPath", withNodes(kArm, R"(, "attach": [{"behaviours": []}])"), "/attach/0/path: missing (required)"},
    {"AttachNotArray", withNodes(kArm, R"(, "attach": {"path": "A"})"), "/attach: expected an array, got an object"},
    {"AttachTwice", withNodes(kArm, R"(, "attach": [{"path": "A/Base"}, {"path": "/A/Base"}])"),
     "/attach/1/path: node 'A/Base' has an entry already (/attach/0); give everything for it there"},
    {"AttachUnknownKey", withNodes(kArm, R"(, "attach": [{"path": "A/Base", "mesh": {"shape": "cube"}}])"),
     "/attach/0/mesh: unknown key 'mesh' (expected: behaviours, comment, matrix, path, position, rotation, scale)"},
    {"AttachMatrixAndPosition", withNodes(kArm, R"(, "attach": [{"path": "A/Base", "position": [0, 0, 0], "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}])"),
     "/attach/0/matrix: cannot be combined with \"position\": give a matrix or position/rotation/scale"},
    {"AttachBadParameter", withNodes(kArm, R"(, "attach": [{"path": "A/Base", "behaviours": [{"type": "Spinner", "sped": 1}]}])"),
     "/attach/0/behaviours/0/sped: Spinner has no parameter 'sped' (its parameters: axis, isRotating, speed; every behaviour also takes type, enabled and comment)"},
    {"ReferenceIntoModelNotFound", withNodes(R"([{"name": "A", "model": "arm.gltf"}, {"name": "M", "behaviours": [{"type": "Orbit", "objectToOrbit": "A/Base/Hand"}]}])"),
     "/nodes/1/behaviours/0/objectToOrbit: no node at path 'A/Base/Hand'"},
};
// clang-format on

class ModelRule : public ::testing::TestWithParam<Case> {};

TEST_P(ModelRule, NamesFilePointerAndProblem) {
    std::string expected = GetParam().message;
    if (const std::size_t at = expected.find("{dir}"); at != std::string::npos)
        expected.replace(at, 5, kDir);
    EXPECT_EQ(errorOf(GetParam().json), "test.json: " + expected);
}

INSTANTIATE_TEST_SUITE_P(SceneFileModel, ModelRule, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SceneFileModel, FromMemoryWithoutAFolderRefusesModels) {
    try {
        parseSceneFile(withNodes(kArm), "mem.json", BehaviourRegistry::withBuiltins());
        FAIL() << "loaded";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  "mem.json: /nodes/0/model: 'arm.gltf': a scene file read from memory cannot "
                  "load models (load it from its file)");
    }
}

::testing::AssertionResult near(const glm::mat4& actual, const glm::dmat4& expected) {
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            if (!(std::abs(actual[c][r] - expected[c][r]) <= 1e-5)) {
                return ::testing::AssertionFailure()
                       << "element [" << c << "][" << r << "]: " << actual[c][r] << " vs "
                       << expected[c][r];
            }
        }
    }
    return ::testing::AssertionSuccess();
}

glm::dmat4 T(double x, double y, double z) {
    return glm::translate(glm::dmat4(1), {x, y, z});
}
glm::dmat4 Rz(double deg) {
    return glm::rotate(glm::dmat4(1), glm::radians(deg), {0, 0, 1});
}
glm::dmat4 Ry(double deg) {
    return glm::rotate(glm::dmat4(1), glm::radians(deg), {0, 1, 0});
}

TEST(SceneFileModel, ModelNodesBecomeChildrenOfTheNode) {
    Scene scene = parse(withNodes(
        R"([{"name": "A", "position": [0, 0, -3], "rotation": {"axis": [0, 1, 0], "angle": 90},
             "model": "arm.gltf", "children": [{"name": "Extra"}]}])"));
    const Transform a = scene.find("A");
    ASSERT_TRUE(a);
    // The model's roots first (importGltfInto), then the file's own children.
    ASSERT_EQ(a.childCount(), 2u);
    EXPECT_EQ(a.child(0).name(), "Base");
    EXPECT_EQ(a.child(1).name(), "Extra");
    const Transform hand = scene.find("A/Base/Arm/Hand");
    ASSERT_TRUE(hand);
    // arm.gltf: Base at (1, 0, 0), Arm at (0, 2, 0) turned 90 degrees about Z, Hand at (0, 1, 0).
    EXPECT_TRUE(near(hand.localToWorldMatrix(),
                     T(0, 0, -3) * Ry(90) * T(1, 0, 0) * T(0, 2, 0) * Rz(90) * T(0, 1, 0)));
}

TEST(SceneFileModel, SceneByIndexOrName) {
    Scene scene = parse(withNodes(R"([{"name": "A", "model": "arm.gltf", "scene": 1},
                                      {"name": "B", "model": "arm.gltf", "scene": "Main"},
                                      {"name": "C", "model": "arm.gltf"}])"));
    EXPECT_TRUE(scene.find("A/Lonely"));
    EXPECT_FALSE(scene.find("A/Base"));
    EXPECT_TRUE(scene.find("B/Base/Arm"));
    EXPECT_TRUE(scene.find("C/Base/Arm"));  // the file's "scene"
    EXPECT_FALSE(scene.find("C/Lonely"));
}

TEST(SceneFileModel, AttachedSpinnerSpinsANodeInsideTheModel) {
    Scene scene =
        parse(withNodes(kArm, R"(, "attach": [{"path": "A/Base/Arm", "comment": "inside the model",
                  "behaviours": [{"type": "Spinner", "axis": [0, 0, 1], "speed": 45}]}])"));
    const Transform arm = scene.find("A/Base/Arm");
    ASSERT_EQ(scene.behavioursOf(arm).size(), 1u);
    ASSERT_NE(dynamic_cast<Spinner*>(scene.behavioursOf(arm)[0]), nullptr);
    simulate(scene, 2.0);  // as sg dump --time 2: 90 more degrees about the arm's own Z
    EXPECT_TRUE(near(scene.find("A/Base/Arm/Hand").localToWorldMatrix(),
                     T(1, 0, 0) * T(0, 2, 0) * Rz(90) * Rz(90) * T(0, 1, 0)));
}

TEST(SceneFileModel, AttachOverridesOnlyWhatItGives) {
    Scene scene = parse(withNodes(kArm, R"(, "attach": [
        {"path": "A/Base/Arm", "position": [0, 3, 0]},
        {"path": "A/Base", "rotation": {"axis": [0, 0, 1], "angle": 90}, "scale": 2},
        {"path": "A/Base/Arm/Hand", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 4,5,6,1]}])"));
    const Transform arm = scene.find("A/Base/Arm");
    EXPECT_EQ(arm.localPosition(), glm::vec3(0, 3, 0));
    // The glTF's rotation stays.
    EXPECT_NEAR(arm.localRotation().z, 0.70710678f, 1e-6f);
    const Transform base = scene.find("A/Base");
    EXPECT_EQ(base.localPosition(), glm::vec3(1, 0, 0));
    EXPECT_EQ(base.localScale(), glm::vec3(2));
    EXPECT_EQ(scene.find("A/Base/Arm/Hand").localPosition(), glm::vec3(4, 5, 6));
}

TEST(SceneFileModel, ReferencesMayPointIntoModels) {
    // The Orbit names a node of a model that comes later in the file.
    Scene scene = parse(withNodes(
        R"([{"name": "Moon", "position": [0, 0, 4],
             "behaviours": [{"type": "Orbit", "objectToOrbit": "/A/Base/Arm/Hand"}]},
            {"name": "A", "model": "arm.gltf"}])"));
    const auto* orbit = dynamic_cast<Orbit*>(scene.behavioursOf(scene.find("Moon")).at(0));
    ASSERT_NE(orbit, nullptr);
    EXPECT_EQ(orbit->objectToOrbit.node, scene.find("A/Base/Arm/Hand"));
}

TEST(SceneFileModel, FailedLoadLeavesNothingBehind) {
    Scene scene = parse(withNodes(R"([{"name": "Kept"}])"));
    // The models load, then the attachment fails.
    const std::string bad = withNodes(R"([{"name": "A", "model": "arm.gltf"},
                                          {"name": "B", "model": "arm.gltf", "scene": 1}])",
                                      R"(, "attach": [{"path": "A/Base",
                                           "behaviours": [{"type": "Spinner"}]},
                                          {"path": "B/Nope"}])");
    EXPECT_THROW(scene = parse(bad), Error);
    EXPECT_EQ(scene.transforms().size(), 1u);
    EXPECT_TRUE(scene.find("Kept"));
    EXPECT_EQ(scene.behaviourCount(), 0u);
}

TEST(SceneFileModel, WarningsOfModelsThatLoadedAreKeptWhenTheFileFails) {
    std::vector<std::string> warnings;
    Scene scene = parse(withNodes(R"([{"name": "W", "model": "warns.gltf"}])"), &warnings);
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_TRUE(warnings[0].starts_with(kDir + "/warns.gltf: ")) << warnings[0];
    EXPECT_NE(warnings[0].find("EXT_unknown_for_tests"), std::string::npos) << warnings[0];
    EXPECT_TRUE(scene.find("W/Thing"));

    warnings.clear();
    EXPECT_THROW(parse(withNodes(R"([{"name": "W", "model": "warns.gltf"}])",
                                 R"(, "attach": [{"path": "W/Nothing"}])"),
                       &warnings),
                 Error);
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(SceneFileModel, LoadsFromItsFileWithModelsBesideIt) {
    std::vector<std::string> warnings;
    Scene scene =
        loadSceneFile(kDir + "/arm_scene.json", BehaviourRegistry::withBuiltins(), &warnings);
    EXPECT_TRUE(warnings.empty());
    ASSERT_TRUE(scene.find("Left/Base/Arm/Hand"));
    ASSERT_TRUE(scene.find("Right/Lonely"));
    EXPECT_TRUE(scene.find("Right/Extra"));
    EXPECT_EQ(scene.find("Right/Lonely").localPosition(), glm::vec3(0, 0, 7));
    const std::vector<Behaviour*> orbit = scene.behavioursOf(scene.find("Right/Lonely"));
    ASSERT_EQ(orbit.size(), 1u);
    ASSERT_NE(dynamic_cast<Orbit*>(orbit[0]), nullptr);
    EXPECT_EQ(dynamic_cast<Orbit*>(orbit[0])->objectToOrbit.node, scene.find("Left/Base/Arm/Hand"));
    EXPECT_EQ(scene.behavioursOf(scene.find("Left/Base/Arm")).size(), 1u);
}

// A scene file named without a folder ("s.json", run in its own folder) has an empty parent
// path: its models are still looked for, and found, in the current folder.
TEST(SceneFileModel, ASceneFileInTheCurrentFolderFindsItsModels) {
    namespace fs = std::filesystem;
    const test::TempFolder folder;
    fs::copy_file(kDir + "/arm.gltf", folder / "arm.gltf");
    const fs::path before = fs::current_path();
    fs::current_path(folder);
    const std::string here = fs::current_path().string();  // where the models are looked for
    struct Row {
        const char* model;
        std::string outcome;
    };
    const std::vector<Row> rows = {
        {"arm.gltf", "loaded"},
        {"nope.gltf",
         "s.json: /nodes/0/model: 'nope.gltf': no such file (looked for '" + here + "/nope.gltf')"},
        {"sub/nope.gltf", "s.json: /nodes/0/model: 'sub/nope.gltf': no such file (looked for '" +
                              here + "/sub/nope.gltf')"},
        {"./nope.gltf", "s.json: /nodes/0/model: './nope.gltf': no such file (looked for '" + here +
                            "/nope.gltf')"},
        {"../arm.gltf",
         "s.json: /nodes/0/model: '../arm.gltf': '..' is not allowed: a model must stay inside "
         "the scene file's folder"},
    };
    for (const Row& row : rows) {
        std::ofstream(folder / "s.json")
            << withNodes(R"([{"name": "A", "model": ")" + std::string(row.model) + R"("}])");
        std::string outcome = "loaded";
        try {
            loadSceneFile("s.json", BehaviourRegistry::withBuiltins());
        } catch (const Error& e) {
            outcome = e.what();
        }
        EXPECT_EQ(outcome, row.outcome) << row.model;
    }
    fs::current_path(before);
}

// A scene file opened through a symbolic link finds its models next to the link, as the name it
// was opened by says, and not next to the file linked to: as a C compiler's #include "x.h" and
// tinygltf's (and so this engine's) glTF buffers and images do. A link is then a way to use one
// scene file with another folder's models; the containment rules stay those of that folder.
TEST(SceneFileModel, ASceneFileOpenedThroughALinkFindsModelsNextToTheLink) {
    namespace fs = std::filesystem;
    const test::TempFolder folder;
    fs::create_directories(folder / "real");
    fs::create_directories(folder / "linked");
    std::ofstream(folder / "real" / "s.json")
        << withNodes(R"([{"name": "A", "model": "arm.gltf"}])");
    fs::copy_file(kDir + "/arm.gltf", folder / "real" / "arm.gltf");
    fs::create_symlink("../real/s.json", folder / "linked" / "s.json");
    const fs::path link = folder / "linked" / "s.json";
    const auto load = [&] { return loadSceneFile(link, BehaviourRegistry::withBuiltins()); };
    EXPECT_TRUE(test::throwsError(load, ErrorCode::ParseError,
                                  link.string() +
                                      ": /nodes/0/model: 'arm.gltf': no such file (looked for '" +
                                      (folder / "linked" / "arm.gltf").string() + "')"));
    fs::copy_file(kDir + "/arm.gltf", folder / "linked" / "arm.gltf");
    EXPECT_TRUE(load().find("A/Base/Arm/Hand"));
}

// Every path that names no model says, absolute, where it was looked for: what the file wrote,
// in the scene file's folder, with "./" dropped. Read from another working directory, the path
// as written does not tell that folder.
TEST(SceneFileModel, APathThatNamesNoModelSaysWhereItLooked) {
    namespace fs = std::filesystem;
    const test::TempFolder folder;
    fs::create_directories(folder / "scenes" / "folder.gltf");
    fs::copy_file(kDir + "/arm.gltf", folder / "arm.gltf");
    fs::create_symlink("../arm.gltf", folder / "scenes" / "outside.gltf");
    const std::string scenes = (folder / "scenes").string();
    struct Row {
        const char* model;
        std::string message;
    };
    const std::vector<Row> rows = {
        {"./sub/nope.gltf",
         "'./sub/nope.gltf': no such file (looked for '" + scenes + "/sub/nope.gltf')"},
        {"folder.gltf",
         "'folder.gltf': not a regular file (looked for '" + scenes + "/folder.gltf')"},
        {"outside.gltf", "'outside.gltf': resolves outside the scene file's folder (looked for '" +
                             scenes + "/outside.gltf')"},
    };
    const fs::path file = folder / "scenes" / "s.json";
    for (const Row& row : rows) {
        std::ofstream(file) << withNodes(R"([{"name": "A", "model": ")" + std::string(row.model) +
                                         R"("}])");
        EXPECT_TRUE(test::throwsError(
            [&] { loadSceneFile(file, BehaviourRegistry::withBuiltins()); }, ErrorCode::ParseError,
            file.string() + ": /nodes/0/model: " + row.message))
            << row.model;
    }
}

TEST(SceneFileModel, TheAssetSceneLoads) {
    Scene scene = loadSceneFile(std::string(SG_SCENES_DIR) + "/gltf_model.json",
                                BehaviourRegistry::withBuiltins());
    for (const char* path :
         {"Robot/Base/Plinth", "Robot/Base/Arm/Segment", "Robot/Base/Arm/Hand"}) {
        const Transform node = scene.find(path);
        ASSERT_TRUE(node) << path;
        const MeshComponent* mesh = scene.meshes().find(node.handle());
        ASSERT_NE(mesh, nullptr) << path;
        EXPECT_NE(mesh->asset, nullptr) << path;
    }
    EXPECT_EQ(scene.behavioursOf(scene.find("Robot/Base")).size(), 1u);
    const auto* orbit = dynamic_cast<Orbit*>(scene.behavioursOf(scene.find("Moon")).at(0));
    ASSERT_NE(orbit, nullptr);
    EXPECT_EQ(orbit->objectToOrbit.node, scene.find("Robot/Base/Arm/Hand"));
    EXPECT_TRUE(scene.mainCamera());
    // The arm is tilted 30 degrees about Z by the scene file: the hand (2.3 up the arm, which
    // stands 0.5 above the plinth's base) is at (-2.3 sin 30, 0.5 + 2.3 cos 30, 0).
    const glm::vec3 hand = scene.find("Robot/Base/Arm/Hand").position();
    EXPECT_NEAR(hand.x, -1.15f, 1e-5f);
    EXPECT_NEAR(hand.y, 0.5f + 2.3f * std::cos(glm::radians(30.0f)), 1e-5f);
    EXPECT_NEAR(hand.z, 0.0f, 1e-5f);
}

}  // namespace
}  // namespace sg
