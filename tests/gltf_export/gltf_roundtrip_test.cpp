// Export, import, compare: every lecture scene (assets/scenes/*.json) written by the glTF writer
// and read back by the engine's importer keeps every node's world matrix, statically and, with
// a bake, at every sampled time.
//
// Tolerances (relative: x max(1, the largest |entry| of the original's world matrix)), and why:
//   static  1e-6. The writer prints each float so that it reads back as the same float, so the
//           locals come back exact, except a rotation the importer renormalizes, which may move by
//           an ulp or two (observed: bit-identical worlds but one node of simple_transform, off
//           by 1.2e-7).
//   baked   1e-5. At a key the animation holds the bake's own sample, but the bake simulates in
//           runs that stop at every key, splitting the reference's 1/60 s step there in two, so
//           behaviours that add up per step round differently; and key times are stored as
//           32-bit floats, so the importer samples up to 1e-7 s off the key. Observed at most
//           1.2e-6 (simple_car driving, after 4 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gltf_export/gltf_file.hpp"
#include "sg/io/gltf_export.hpp"
#include "sg/io/gltf_import.hpp"
#include "sg/io/input_script.hpp"
#include "sg/io/scene_file.hpp"
#include "sg/io/scene_loader.hpp"
#include "support/temp_folder.hpp"

namespace sg {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> lectureScenes() {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(SG_SCENES_DIR)) {
        if (entry.path().extension() == ".json")
            out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

Scene loadOriginal(const fs::path& path) {
    return loadScene(path, BehaviourRegistry::withBuiltins());
}

// Every node of `original` against the same node in `imported`, which holds the original's
// roots under one root named after the file (the importer's rule).
void expectSameWorlds(Scene& original, Scene& imported, const std::string& importedRoot,
                      float tolerance, const std::string& context) {
    std::size_t compared = 0;
    for (Transform node : original.transforms().hierarchyOrder()) {
        const std::string path = importedRoot + "/" + node.path();
        Transform copy = imported.find(path);
        ASSERT_TRUE(copy) << context << ": no node " << path << " in the imported scene";
        const glm::mat4 a = node.localToWorldMatrix();
        const glm::mat4 b = copy.localToWorldMatrix();
        float scale = 1.0f;
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r)
                scale = std::max(scale, std::abs(a[c][r]));
        }
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                EXPECT_NEAR(b[c][r], a[c][r], tolerance * scale)
                    << context << ": " << node.path() << " world[" << c << "][" << r << "]";
            }
        }
        ++compared;
    }
    EXPECT_GT(compared, 0u) << context;
    // Nothing else was added below the import root.
    EXPECT_EQ(imported.transforms().size(), original.transforms().size() + 1) << context;
}

TEST(GltfRoundTrip, EveryLectureSceneKeepsItsWorldMatrices) {
    const auto scenes = lectureScenes();
    ASSERT_GE(scenes.size(), 4u);
    const test::TempFolder dir;
    for (const fs::path& path : scenes) {
        for (const char* ext : {".glb", ".gltf"}) {
            Scene original = loadOriginal(path);
            const fs::path out = dir / (path.stem().string() + ext);
            exportGltf(original, out);
            Scene imported = loadScene(out, BehaviourRegistry::withBuiltins());
            expectSameWorlds(original, imported, path.stem().string(), 1e-6f, out.string());
            EXPECT_EQ(imported.meshes().size(), original.meshes().size()) << out;
            EXPECT_EQ(imported.cameras().size(), original.cameras().size()) << out;
            EXPECT_EQ(imported.lights().size(), original.lights().size()) << out;
            EXPECT_EQ(imported.ambient, original.ambient) << out;
            EXPECT_EQ(imported.background, original.background) << out;
        }
    }
}

// glTF has no place for them; the writer keeps them in scenes[0].extras.sg, and the importer
// reads them back when the file is a scene of its own.
TEST(GltfRoundTrip, AmbientAndBackgroundComeBack) {
    Scene original;
    original.create("Empty");
    original.ambient = {0.8f, 0.1f, 0.3f};
    original.background = {1.0f, 0.0f, 0.123456789f};
    const test::TempFolder dir;
    const fs::path out = dir / "settings.gltf";
    exportGltf(original, out);
    const Scene imported = loadScene(out, BehaviourRegistry::withBuiltins());
    EXPECT_EQ(imported.ambient, original.ambient);
    EXPECT_EQ(imported.background, original.background);
}

// Built-in shapes' vertices are written once per shape, for all their colours; the importer
// shares what the file shares, and the next export writes it once again: export, import and
// export give the same buffer (it grew by a copy per colour each round, and a file of 60,000
// spheres did not load back).
TEST(GltfRoundTrip, SharedGeometryIsWrittenOnceAgain) {
    Scene original;
    for (int i = 0; i < 4; ++i) {
        MeshComponent sphere;
        sphere.mesh = i < 3 ? BuiltinMesh::Sphere : BuiltinMesh::Cube;
        sphere.color = glm::vec3(0.25f * float(i), 0.5f, 1.0f);
        original.meshes().set(original.create("S" + std::to_string(i)).handle(), sphere);
    }
    const std::vector<std::uint8_t> bytes = encodeGltf(original, GltfContainer::Binary);
    const test::GltfFile first = test::parseGltfBytes(bytes);
    Scene imported = importGltfFromMemory(bytes, "spheres.glb");
    const auto geometry = [&](const char* name) {
        return imported.meshes().find(imported.find(name).handle())->asset->primitives[0].geometry;
    };
    EXPECT_EQ(geometry("spheres/S0"), geometry("spheres/S2"));
    EXPECT_NE(geometry("spheres/S0"), geometry("spheres/S3"));
    const test::GltfFile second = test::parseGltfBytes(encodeGltf(imported, GltfContainer::Binary));
    EXPECT_EQ(second.bin.size(), first.bin.size());
    EXPECT_EQ(second.json["accessors"].size(), first.json["accessors"].size());
    EXPECT_EQ(second.json["meshes"].size(), 4u);
}

// The glTF scene's name is written back, so that a file exported from a scene picked by name
// offers it by that name too.
TEST(GltfRoundTrip, TheScenesNameComesBack) {
    Scene named;
    named.create("Empty");
    named.name = "Day";
    const std::vector<std::uint8_t> bytes = encodeGltf(named, GltfContainer::Json);
    EXPECT_EQ(test::parseGltfBytes(bytes).json["scenes"][0]["name"], "Day");
    GltfImportOptions options;
    options.scene = std::string("Day");
    const Scene imported = importGltfFromMemory(bytes, "day.gltf", {}, options);
    EXPECT_EQ(imported.name, "Day");
    EXPECT_FALSE(test::parseGltfBytes(encodeGltf(Scene(), GltfContainer::Json))
                     .json["scenes"][0]
                     .contains("name"));
}

TEST(GltfRoundTrip, BakedMotionReplaysTheBehavioursAtTheKeys) {
    constexpr double kEnd = 4.0;
    // Key times (30 fps), the last one (the clip's duration) included: a looping clip shows its
    // last key there, not its first.
    const std::vector<double> times = {0.0, 0.5, 1.0, 4.0 / 3.0, 2.5, 3.9, kEnd};
    const test::TempFolder dir;
    for (const fs::path& path : lectureScenes()) {
        // Key presses for the scenes that only move when asked: the car drives and turns, the
        // cube's net folds.
        std::optional<InputScript> script;
        if (path.stem() == "simple_car")
            script = InputScript::load(fs::path(SG_EXPORT_TEST_DATA) / "drive.txt");
        if (path.stem() == "simple_cube3d")
            script = InputScript::load(fs::path(SG_TEST_DATA) / "space_tap.txt");
        const InputScript* input = script ? &*script : nullptr;

        Scene baked = loadOriginal(path);
        GltfBakeOptions bake;
        bake.end = kEnd;
        bake.fps = 30.0;
        bake.input = input;
        const BakedAnimation animation = bakeAnimation(baked, bake);
        GltfExportOptions options;
        options.animation = &animation;
        const fs::path out = dir / (path.stem().string() + "_baked.glb");
        exportGltf(baked, out, options);

        for (double t : times) {
            Scene original = loadOriginal(path);
            simulate(original, t, kDefaultTimeStep, input);  // what `sg dump --time t` shows
            Scene imported = loadScene(out, BehaviourRegistry::withBuiltins());
            simulate(imported, t);
            expectSameWorlds(original, imported, path.stem().string() + "_baked", 1e-5f,
                             out.string() + " at " + std::to_string(t) + " s");
        }
    }
}

// A key that splits a step shows the step's later presses from the step's start (the one place
// where the bake and a straight run to the key differ): `keys` is the script as seen from `time`.
struct EarlyKey {
    double time = -1.0;
    const char* keys = "";
};

// Bakes the scene `load` gives over [start, end] at `fps`, with the input script `keys`, writes
// and imports it, and compares the import at every key with a straight run to that key (what
// `sg dump --time` shows), at `early.time` with `early.keys` instead.
void expectBakeReplaysAtEveryKey(const std::function<Scene()>& load, const std::string& keys,
                                 double start, double end, double fps, const std::string& context,
                                 const EarlyKey& early = {}) {
    const InputScript script = InputScript::parse(keys);
    const InputScript earlyScript = InputScript::parse(early.keys);
    Scene baked = load();
    const BakedAnimation animation =
        bakeAnimation(baked, {.start = start, .end = end, .fps = fps, .input = &script});
    GltfExportOptions options;
    options.animation = &animation;
    const test::TempFolder dir;
    const fs::path out = dir / "baked.glb";
    exportGltf(baked, out, options);
    Scene imported = loadScene(out, BehaviourRegistry::withBuiltins());
    for (double t : animation.times) {
        Scene original = load();
        simulate(original, t, kDefaultTimeStep, t == early.time ? &earlyScript : &script);
        simulate(imported, t);  // the animation's pose depends on the time only
        expectSameWorlds(original, imported, "baked", 1e-5f,
                         context + " at " + std::to_string(t) + " s");
    }
}

Scene sceneOfText(const char* json) {
    return parseSceneFile(json, "bake.json", BehaviourRegistry::withBuiltins());
}

Scene loadMover() {
    return sceneOfText(R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "Car", "behaviours": [{"type": "Mover", "speed": 10}]}]})");
}

// The bake stops at every key; keys off the 1/60 s step grid (1/24 s, 0.01 + 1/30 s) must not
// shift the steps after them, or a key press lands in another step than in `sg dump`'s run.
TEST(GltfRoundTrip, KeysOffTheStepGridKeepTheStepsOfAStraightRun) {
    struct Row {
        std::function<Scene()> load;
        const char* keys;
        double start, end, fps;
    };
    const std::function<Scene()> transform = [] {
        return loadOriginal(fs::path(SG_SCENES_DIR) / "simple_transform.json");
    };
    for (const Row& row : {
             Row{loadMover, "0.05 down W\n", 0.0, 0.5, 24.0},
             Row{loadMover, "0.05 down W\n", 0.01, 0.51, 30.0},
             Row{transform, "0.6 down W\n1.3 up W\n", 0.5, 2.9, 24.0},
         }) {
        expectBakeReplaysAtEveryKey(row.load, row.keys, row.start, row.end, row.fps,
                                    std::to_string(row.start) + ":" + std::to_string(row.end) +
                                        " at " + std::to_string(row.fps) + " fps");
    }
}

Scene loadSpinner() {
    return sceneOfText(R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "Top", "behaviours": [{"type": "Spinner", "axis": [0, 1, 0], "speed": 90}]}]})");
}

// At 24 fps the keys 1/24 s and 3/24 s split the 1/60 s steps [2/60, 3/60) and [7/60, 8/60)
// in two. A straight run (`sg dump --time`) applies a press before the step that covers it, from
// the step's start; so must the bake, whichever part of the split step the press is in, and
// hold a tap for the whole step. A key before a press in its step shows the press from the
// step's start (EarlyKey), but never one at or after the bake's end.
TEST(GltfRoundTrip, PressesInAStepThatAKeySplitsActFromTheStepsStart) {
    struct Row {
        std::function<Scene()> load;
        const char* keys;
        double end;
        EarlyKey early;
    };
    constexpr double kKey = 1.0 / 24.0;
    for (const Row& row : {
             Row{loadMover, "0.045 down W\n", 0.25, {kKey, "0.04 down W\n"}},
             Row{loadMover, "0.045 tap W\n", 0.25, {kKey, "0.04 tap W\n"}},
             Row{loadMover, "0.0375 tap W\n", 0.25, {}},               // before the key
             Row{loadMover, "0.0375 down W\n0.039 up W\n", 0.25, {}},  // a tap by down and up
             Row{loadMover, "0.041666666666666664 down W\n", 0.25, {kKey, "0.04 down W\n"}},
             Row{loadMover, "0.05 down W\n", 0.25, {}},  // on a step boundary
             Row{loadMover, "0 down W\n0.045 up W\n", 0.25, {kKey, "0 down W\n0.04 up W\n"}},
             Row{loadMover,
                 "0 down W\n0.0375 up W\n0.045 down W\n",
                 0.25,
                 {kKey, "0 down W\n0.0375 up W\n0.04 down W\n"}},
             Row{loadSpinner, "0.13 tap Space\n", 0.25, {3.0 / 24.0, "0.12 tap Space\n"}},
             Row{loadMover, "0.044 down W\n", 0.045, {kKey, "0.04 down W\n"}},  // ends in the step
             Row{loadMover, "0.048 down W\n", 0.045, {}},                       // after the end
         }) {
        std::string keys = row.keys;
        std::replace(keys.begin(), keys.end(), '\n', ';');
        expectBakeReplaysAtEveryKey(row.load, row.keys, 0.0, row.end, 24.0,
                                    "'" + keys + "' to " + std::to_string(row.end) + " s",
                                    row.early);
    }
}

// float(T1) < T1 for these ends: a clip that lasted float(T1) would wrap T1 itself back to the
// pose at 0 when played looping.
TEST(GltfRoundTrip, TheBakesEndShowsTheLastKey) {
    const std::function<Scene()> bouncer = [] {
        return sceneOfText(R"({"format": "sg-scene", "version": 1, "nodes": [{"name": "Cube",
            "behaviours": [{"type": "Bouncer", "speed": 1, "distance": 1,
                            "direction": [1, 0, 0]}]}]})");
    };
    for (double end : {2.3, 0.51, 2.8, 3.55}) {
        ASSERT_LT(double(float(end)), end);
        expectBakeReplaysAtEveryKey(bouncer, "", 0.0, end, 10.0,
                                    "0:" + std::to_string(end) + " at 10 fps");
    }
}

}  // namespace
}  // namespace sg
