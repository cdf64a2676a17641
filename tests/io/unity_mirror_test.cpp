// The recipe of docs/scene-format.md for Unity's picture: mirror a lecture scene's numbers
// (z -> -z) and the behaviours' parameters, keep the camera and light (the files give Unity's
// defaults already mirrored), and the scene plays as the mirror image S M S of Unity's, frame by
// frame. Unity's own run is ours on Unity's numbers: the formulas are the same, only the frame
// differs (docs/conventions.md); its camera and light are the files', mirrored back.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/string_cast.hpp>
#include <nlohmann/json.hpp>

#include "sg/behaviours/behaviour_registry.hpp"
#include "sg/io/input_script.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/scene/simulation.hpp"

namespace sg {
namespace {

using nlohmann::json;

// S = diag(1, 1, -1): the mirror between Unity's frame and ours.
const glm::mat4 kMirror = glm::scale(glm::mat4(1.0f), {1.0f, 1.0f, -1.0f});

json mirrorPoint(const json& p) {
    return {p[0], p[1], -p[2].get<double>()};
}
// An axial vector (a rotation axis) mirrors as -S a.
json mirrorAxis(const json& a) {
    return {-a[0].get<double>(), -a[1].get<double>(), a[2]};
}
// S R S turns by -angle about X and Y and by +angle about Z, in any order.
json mirrorEuler(const json& angles, const std::string& order) {
    json out = angles;
    for (std::size_t i = 0; i < 3; ++i) {
        if (order[i] != 'Z')
            out[i] = -angles[i].get<double>();
    }
    return out;
}

void mirrorBehaviour(json& b) {
    const std::string type = b["type"];
    if (type == "Spinner") {
        b["axis"] = mirrorAxis(b.value("axis", json{0, 0, 1}));
    } else if (type == "Bouncer") {
        b["direction"] = mirrorPoint(b.value("direction", json{0, 1, 0}));
    } else if (type == "RotateFromTo") {
        for (const char* key : {"fromRotation", "toRotation"})
            b[key] = mirrorEuler(b.value(key, json{0, 0, 0}), "XYZ");
    } else if (type == "Orbit") {
        b["speed"] = -b.value("speed", 30.0);
    } else if (type == "Mover") {
        b["speed"] = -b.value("speed", 10.0);
        b["turnSpeed"] = -b.value("turnSpeed", 90.0);
    }
}

// Mirrors the nodes that are cameras or lights (`lenses`) or the others (!lenses), recursively.
void mirrorNodes(json& nodes, bool lenses) {
    for (json& node : nodes) {
        if ((node.contains("camera") || node.contains("light")) == lenses) {
            if (node.contains("position"))
                node["position"] = mirrorPoint(node["position"]);
            if (node.contains("rotation")) {
                json& r = node["rotation"];
                if (r.contains("euler"))
                    r["euler"] = mirrorEuler(r["euler"], r.value("order", std::string("XYZ")));
                if (r.contains("axis"))
                    r["axis"] = mirrorAxis(r["axis"]);
                if (r.contains("quat"))
                    r["quat"] = {-r["quat"][0].get<double>(), -r["quat"][1].get<double>(),
                                 r["quat"][2], r["quat"][3]};
            }
            if (node.contains("matrix")) {  // S M S: entry (row r, column c) times s_r s_c
                json& m = node["matrix"];
                for (int i = 0; i < 16; ++i) {
                    if ((i / 4 == 2) != (i % 4 == 2))
                        m[std::size_t(i)] = -m[std::size_t(i)].get<double>();
                }
            }
            if (node.contains("behaviours")) {
                for (json& b : node["behaviours"])
                    mirrorBehaviour(b);
            }
        }
        if (node.contains("children"))
            mirrorNodes(node["children"], lenses);
    }
}

json readScene(const char* file) {
    std::ifstream in(std::string(SG_SCENES_DIR) + "/" + file);
    std::stringstream text;
    text << in.rdbuf();
    return json::parse(text.str());
}

Scene play(const json& doc, const char* script, double seconds) {
    Scene scene = parseSceneFile(doc.dump(), "mirrored.json", BehaviourRegistry::withBuiltins());
    const InputScript input = InputScript::parse(script, "keys.txt");
    simulate(scene, seconds, kDefaultTimeStep, &input);
    return scene;
}

// A lecture scene played twice with the same keys: on Unity's numbers (the file with its camera
// and light mirrored back) and converted by the recipe (everything else mirrored).
struct MirroredRuns {
    Scene unity;
    Scene ours;
};
MirroredRuns playBoth(const char* file, const char* keys, double seconds) {
    json unityNumbers = readScene(file);
    mirrorNodes(unityNumbers["nodes"], true);
    json converted = readScene(file);
    mirrorNodes(converted["nodes"], false);
    return {play(unityNumbers, keys, seconds), play(converted, keys, seconds)};
}

// The largest difference between `ours` and S M S of Unity's `unity`, over `ours`'s nodes
// except `skip`, named.
std::string largestDifference(Scene& ours, Scene& unity, float& largest,
                              const std::string& skip = "") {
    std::string where;
    largest = 0.0f;
    for (Transform node : ours.transforms().hierarchyOrder()) {
        if (node.path() == skip)
            continue;
        const glm::mat4 expected = kMirror * unity.find(node.path()).localToWorldMatrix() * kMirror;
        const glm::mat4 actual = node.localToWorldMatrix();
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                const float d = std::abs(actual[c][r] - expected[c][r]);
                if (!(d <= largest)) {
                    largest = d;
                    where = node.path() + " " + glm::to_string(actual) + " against " +
                            glm::to_string(expected);
                }
            }
        }
    }
    return where;
}

struct MirrorCase {
    const char* name;
    const char* file;
    const char* keys;  // an input script
    double seconds;
};

// Keys that drive every behaviour's input: the Mover forward, turning both ways, circling the
// camera; Space folds the net and stops and restarts the Spinners.
const MirrorCase kMirrorCases[] = {
    {"SimpleTransform", "simple_transform.json",
     "0 down W\n0.4 up W\n0.4 down A\n0.7 up A\n0.7 down D\n0.8 up D\n0.9 tap R\n1.2 tap Space\n",
     2.0},
    {"SimpleCar", "simple_car.json", "0.5 tap Space\n1 tap Space\n", 2.0},
    {"SimpleSolar", "simple_solar.json", "", 5.0},
    {"SimpleCube3D", "simple_cube3d.json", "0 tap Space\n2 tap Space\n", 2.5},
};

class UnityMirror : public ::testing::TestWithParam<MirrorCase> {};

TEST_P(UnityMirror, ConvertedScenePlaysAsTheMirrorOfUnitys) {
    const MirrorCase& c = GetParam();
    MirroredRuns runs = playBoth(c.file, c.keys, c.seconds);
    float largest = 0.0f;
    const std::string where = largestDifference(runs.ours, runs.unity, largest);
    // float world matrices of the same products in other signs: a few ulps of numbers up to 10
    EXPECT_LE(largest, 4e-6f) << where;
}

INSTANTIATE_TEST_SUITE_P(LectureScenes, UnityMirror, ::testing::ValuesIn(kMirrorCases),
                         [](const auto& info) { return std::string(info.param.name); });

// The one exception: L turns the Mover's +Z at the camera, where the mirror of Unity's LookAt
// turns -Z there (the mirror maps Unity's forward, +Z, to our -Z). So the converted Cube is the
// mirror of Unity's turned half round its up axis.
TEST(UnityMirror, MoversLookAtTurnsPlusZNotTheMirrorsMinusZ) {
    MirroredRuns runs =
        playBoth("simple_transform.json", "0 down W\n0.3 up W\n0.3 down L\n0.5 up L\n", 0.5);
    Scene& unity = runs.unity;
    Scene& ours = runs.ours;
    float largest = 0.0f;
    const std::string where = largestDifference(ours, unity, largest, "Cube");
    EXPECT_LE(largest, 4e-6f) << where;
    const glm::mat4 halfTurn = glm::rotate(glm::mat4(1.0f), glm::pi<float>(), {0.0f, 1.0f, 0.0f});
    const glm::mat4 expected = kMirror * unity.find("Cube").localToWorldMatrix() * kMirror;
    const glm::mat4 actual = ours.find("Cube").localToWorldMatrix();
    for (int c = 0; c < 4; ++c) {
        for (int r = 0; r < 4; ++r) {
            EXPECT_NEAR(actual[c][r], (expected * halfTurn)[c][r], 4e-6f) << c << ", " << r;
            if (c == 2 && r == 2) {  // the forward axis' z: facing the camera, not away from it
                EXPECT_GT(std::abs(actual[c][r] - expected[c][r]), 1.0f);
            }
        }
    }
}

}  // namespace
}  // namespace sg
