// The session without a window: keys reach the scene or run commands, loads that fail keep the
// scene, scripts play, the clock and the camera switch as the keys say.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "sg/behaviours/orbit.hpp"
#include "sg/behaviours/spinner.hpp"
#include "sg/io/input_script.hpp"
#include "support/temp_folder.hpp"
#include "viewer_session.hpp"

namespace sg::viewer {
namespace {

namespace fs = std::filesystem;

const fs::path kAssets = SG_SOURCE_DIR "/assets";

ViewerSession openSolar(std::optional<double> step = 1.0 / 64.0) {
    ViewerSession session(kAssets, step);
    EXPECT_TRUE(session.openLectureScene(2));
    return session;
}

Spinner& earthSpinner(ViewerSession& session) {
    Transform earth = session.scene().find("SimpleSolar/Earth/EarthObject");
    return dynamic_cast<Spinner&>(*session.scene().behavioursOf(earth).at(0));
}

TEST(ViewerSession, OpensTheLectureScenesByKey) {
    ViewerSession session = openSolar();
    EXPECT_EQ(session.scenePath().filename(), "simple_solar.json");
    EXPECT_EQ(session.message().kind, MessageKind::Info);
    session.keyDown(Key::Digit2);
    EXPECT_EQ(session.scenePath().filename(), "simple_car.json");
    EXPECT_TRUE(session.scene().find("SimpleCar"));
    session.keyDown(Key::Digit1);
    EXPECT_TRUE(session.scene().find("CubeTransform/Yellow"));
}

TEST(ViewerSession, AFailedLoadKeepsTheSceneAndSaysWhy) {
    ViewerSession session = openSolar();
    const std::uint64_t generation = session.sceneGeneration();
    EXPECT_FALSE(session.open(SG_SOURCE_DIR "/tests/data/scenes/bad_reference.json"));
    EXPECT_EQ(session.message().kind, MessageKind::Error);
    EXPECT_NE(session.message().text.find("bad_reference.json"), std::string::npos);
    EXPECT_EQ(session.sceneGeneration(), generation);
    EXPECT_TRUE(session.scene().find("SimpleSolar/Earth"));
    EXPECT_FALSE(session.open("/no/such/file.json"));
    EXPECT_FALSE(session.open(SG_SOURCE_DIR "/README.md"));  // not a kind the loader knows
    EXPECT_TRUE(session.scene().find("SimpleSolar/Earth"));
}

// The file is named once: a parse error starts with the file's path, which "Could not open"
// named again ("Could not open x.json: /tmp/.../x.json: /nodes/0/name: ...").
TEST(ViewerSession, AFailedReloadNamesTheFileOnce) {
    const sg::test::TempFolder folder;
    const fs::path file = folder / "x.json";
    const auto write = [&](const char* nodes) {
        std::ofstream(file) << R"({"format": "sg-scene", "version": 1, "nodes": )" << nodes << "}";
    };
    write(R"([{"name": "A"}])");
    ViewerSession session(kAssets, std::nullopt);
    ASSERT_TRUE(session.open(file)) << session.message().text;
    write(R"([{"name": ""}])");
    EXPECT_FALSE(session.reload());
    EXPECT_EQ(session.message().text, "Could not open x.json: /nodes/0/name: empty name");
}

// A loader's error that quotes the file already names it, and is said as it is ("Could not open
// x.json: loadSceneFile(): cannot open 'x.json': ..." named it twice); a parse error, about a
// glTF's missing buffer say, still says which scene it was.
TEST(ViewerSession, AFileTheLoaderNamesIsNamedOnce) {
    const sg::test::TempFolder folder;
    fs::create_directory(folder / "d.json");
    const fs::path gltf = folder / "m.gltf";
    std::ofstream(gltf) << R"({"asset": {"version": "2.0"},
        "buffers": [{"uri": "gone.bin", "byteLength": 4}]})";
    struct Case {
        fs::path path;
        std::string message;
    };
    const Case cases[] = {
        {folder / "x.json", "loadSceneFile(): cannot open '" + (folder / "x.json").string() +
                                "': No such file or directory"},
        {folder / "d.json", "loadSceneFile(): '" + (folder / "d.json").string() +
                                "': not a regular file (a directory)"},
        {gltf, "Could not open m.gltf: /buffers/0/uri: 'gone.bin': no such file"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.path.string());
        ViewerSession session(kAssets, std::nullopt);
        EXPECT_FALSE(session.open(c.path));
        EXPECT_EQ(session.message().kind, MessageKind::Error);
        EXPECT_EQ(session.message().text, c.message);
    }
}

TEST(ViewerSession, MissingAssetsAreAnErrorNotACrash) {
    ViewerSession session({}, std::nullopt);
    EXPECT_FALSE(session.openLectureScene(0));
    EXPECT_FALSE(session.hasScene());
    EXPECT_EQ(session.message().kind, MessageKind::Error);
    session.advance(0.1);  // nothing to advance
}

TEST(ViewerSession, SceneKeysGoToTheInputViewerKeysDoNot) {
    ViewerSession session = openSolar();
    session.keyDown(Key::W);
    EXPECT_TRUE(session.input().held(Key::W));
    session.keyUp(Key::W);
    session.keyDown(Key::P);
    EXPECT_FALSE(session.input().held(Key::P));
    EXPECT_TRUE(session.time().paused());
    session.keyDown(Key::G);
    session.keyDown(Key::Z);
    session.keyDown(Key::H);
    EXPECT_TRUE(session.flags().grid);
    EXPECT_TRUE(session.flags().wireframe);
    EXPECT_TRUE(session.flags().help);
    session.keyDown(Key::F12);
    EXPECT_TRUE(session.takeScreenshotRequest());
    EXPECT_FALSE(session.takeScreenshotRequest());
}

TEST(ViewerSession, SpaceTogglesTheSpinners) {
    ViewerSession session = openSolar();
    session.advance(0.0);
    EXPECT_TRUE(earthSpinner(session).isRotating);
    session.keyDown(Key::Space);
    session.keyUp(Key::Space);
    session.advance(0.0);
    EXPECT_FALSE(earthSpinner(session).isRotating);
}

TEST(ViewerSession, ScriptsPlayOnTheViewersClock) {
    ViewerSession session = openSolar(0.25);
    const InputScript script = InputScript::parse("0.5 tap P\n1 tap 2\n");
    for (int n = 0; n < 3; ++n) {
        session.playScript(script, n * 0.25, (n + 1) * 0.25);
        session.advance(0.0);
    }
    EXPECT_TRUE(session.time().paused());
    EXPECT_EQ(session.scene().time(), 0.5);
    session.playScript(script, 0.75, 1.0);  // nothing in [0.75, 1)
    EXPECT_EQ(session.scenePath().filename(), "simple_solar.json");
    session.playScript(script, 1.0, 1.25);
    EXPECT_EQ(session.scenePath().filename(), "simple_car.json");
}

TEST(ViewerSession, ResetReloadsKeepingTheSelection) {
    ViewerSession session = openSolar();
    ASSERT_TRUE(session.selectPath("SimpleSolar/Earth"));
    for (int i = 0; i < 10; ++i)
        session.advance(0.0);
    EXPECT_GT(session.scene().time(), 0.0);
    session.keyDown(Key::Home);
    EXPECT_EQ(session.scene().time(), 0.0);
    ASSERT_TRUE(session.selected());
    EXPECT_EQ(session.selected().path(), "SimpleSolar/Earth");
    EXPECT_FALSE(session.selectPath("SimpleSolar/Pluto"));
}

// A selected node that the reloaded file renamed or removed is said to be gone, as a held camera
// that is gone is, and not dropped without a word.
TEST(ViewerSession, AResetThatLosesTheSelectionSaysSo) {
    const sg::test::TempFolder folder;
    const fs::path file = folder / "x.json";
    std::ofstream(file) << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "A", "children": [{"name": "B"}]}]})";
    ViewerSession session(kAssets, std::nullopt);
    ASSERT_TRUE(session.open(file)) << session.message().text;
    ASSERT_TRUE(session.selectPath("A/B"));
    std::ofstream(file) << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "A", "children": [{"name": "C"}]}]})";
    ASSERT_TRUE(session.reload());
    EXPECT_FALSE(session.selected());
    EXPECT_EQ(session.message().kind, MessageKind::Info);
    EXPECT_EQ(session.message().text,
              "Reset x.json (2 nodes); the selected 'A/B' is not in it any more");
    ASSERT_TRUE(session.reload());  // nothing selected: nothing lost
    EXPECT_EQ(session.message().kind, MessageKind::Info);
    EXPECT_EQ(session.message().text, "Reset x.json (2 nodes)");
}

TEST(ViewerSession, ScrubbingBackAndForthGivesTheSameScene) {
    ViewerSession session = openSolar();
    session.scrubTo(2.0);
    const glm::vec3 at2 = session.scene().find("SimpleSolar/Earth").position();
    session.scrubTo(3.0);
    session.scrubTo(2.0);  // back: reload and run again
    EXPECT_EQ(session.scene().time(), 2.0);
    EXPECT_EQ(session.scene().find("SimpleSolar/Earth").position(), at2);
}

// A time typed into the slider is stepped to at 1/60 s: 1e9 s ran for days. Past sg dump's cap of
// ten million steps it is refused, before anything changes.
TEST(ViewerSession, ScrubbingPastTheStepCapIsRefusedKeepingTheScene) {
    ViewerSession session = openSolar();
    session.scrubTo(2.0);
    const glm::vec3 at2 = session.scene().find("SimpleSolar/Earth").position();
    for (const double time :
         {1e9, 2.0 + 1e7 / 60.0 + 1.0, std::numeric_limits<double>::infinity()}) {
        session.scrubTo(time);
        EXPECT_EQ(session.scene().time(), 2.0) << time;
        EXPECT_EQ(session.scene().find("SimpleSolar/Earth").position(), at2);
        EXPECT_EQ(session.message().kind, MessageKind::Error);
    }
    session.scrubTo(1e9);
    EXPECT_EQ(session.message().text,
              "Refused to scrub to 1e+09 s: that is more than 10000000 steps of "
              "0.016666666666666666 s (sg dump's cap); kept the scene at 2 s");
}

TEST(ViewerSession, FrameSelectionSwitchesToTheOrbitCamera) {
    ViewerSession session = openSolar();
    EXPECT_FALSE(session.usingOrbitCamera());  // the scene has a camera
    ASSERT_TRUE(session.selectPath("SimpleSolar/Earth/EarthObject"));
    session.keyDown(Key::F);
    EXPECT_TRUE(session.usingOrbitCamera());
    EXPECT_NEAR(session.orbit().target.x, 6.0f, 1e-4f);  // the Earth's cube starts at (6, 0, 0)
    session.useSceneCamera("");
    EXPECT_FALSE(session.usingOrbitCamera());
}

// A camera is held by the path flattenScene() found it at, however it was asked for, so that
// the Camera menu ticks it and the status bar names it. Two cameras called Cam are told apart
// by their paths (a name they share is refused, as sg render refuses it).
TEST(ViewerSession, ACameraIsHeldByItsPath) {
    const struct {
        const char* request;
        const char* path;
    } cases[] = {{"Front/Cam", "Front/Cam"},
                 {"Back/Cam", "Back/Cam"},
                 {"/Back/Cam", "Back/Cam"},
                 {"Side", "Rig/Side"}};
    for (const auto& c : cases) {
        SCOPED_TRACE(c.request);
        ViewerSession session(kAssets, std::nullopt);
        ASSERT_TRUE(session.open(SG_SOURCE_DIR "/tests/viewer/data/two_rigs.json"))
            << session.message().text;
        session.applyCameraOption(c.request, {64, 48});
        render::SceneFrame frame;
        ASSERT_TRUE(session.flatten({64, 48}, frame)) << session.message().text;
        EXPECT_EQ(frame.cameraPath, c.path);
        EXPECT_EQ(session.sceneCamera(), c.path);
        EXPECT_FALSE(session.usingOrbitCamera());
    }
    ViewerSession session(kAssets, std::nullopt);
    ASSERT_TRUE(session.open(SG_SOURCE_DIR "/tests/viewer/data/two_rigs.json"));
    session.useSceneCamera("Cam");
    render::SceneFrame frame;
    EXPECT_TRUE(session.flatten({64, 48}, frame));  // the main camera instead
    EXPECT_EQ(frame.cameraPath, "Front/Cam");
    EXPECT_EQ(session.sceneCamera(), "");
    EXPECT_EQ(session.message().text,
              "Camera 'Cam': flattenScene(): 2 cameras are called 'Cam'; give one of their paths: "
              "'Front/Cam', 'Back/Cam'");
}

// Loading warns of references on a cycle, which one of them reads a step late; an inspector
// edit that closes a cycle (enabling a behaviour on it, retargeting a reference) is warned of
// as well, once, naming the behaviour, its reference and the cycle. One that opens it says
// nothing, and the cycle that loaded warned is no news.
TEST(ViewerSession, AnEditThatClosesACycleOfReferencesIsWarnedOf) {
    const sg::test::TempFolder folder;
    const fs::path file = folder / "cycle.json";
    std::ofstream(file) << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "A", "position": [3, 0, 0],
         "behaviours": [{"type": "Orbit", "objectToOrbit": "B"}]},
        {"name": "B", "behaviours": [{"type": "Orbit", "objectToOrbit": "C", "enabled": false}]},
        {"name": "C", "position": [0, 0, 3]}]})";
    ViewerSession session(kAssets, std::nullopt);
    ASSERT_TRUE(session.open(file)) << session.message().text;
    const std::string opened = "Opened cycle.json (3 nodes)";
    EXPECT_EQ(session.message().text, opened);
    Behaviour& orbitB = *session.scene().behavioursOf(session.scene().find("B")).at(0);
    auto& targetB = dynamic_cast<Orbit&>(orbitB).objectToOrbit;
    orbitB.enabled = true;  // B follows C: no cycle
    session.checkReferenceCycles();
    EXPECT_EQ(session.message().text, opened);

    const std::string warning =
        "Warning: Orbit on 'A': its objectToOrbit 'B' is seen a step late: 'B' is moved by a "
        "behaviour of 'B', which follows 'A' in turn (the references form a cycle, which no "
        "order of the frame satisfies)";
    targetB.node = session.scene().find("A");  // B follows A, which follows B
    session.checkReferenceCycles();
    EXPECT_EQ(session.message().kind, MessageKind::Info);
    EXPECT_EQ(session.message().text, warning);
    session.inform("something else");
    session.checkReferenceCycles();  // nothing changed: said once
    EXPECT_EQ(session.message().text, "something else");
    orbitB.enabled = false;
    session.checkReferenceCycles();
    EXPECT_EQ(session.message().text, "something else");
    orbitB.enabled = true;
    session.checkReferenceCycles();
    EXPECT_EQ(session.message().text, warning);

    std::ofstream(file) << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "A", "behaviours": [{"type": "Orbit", "objectToOrbit": "B"}]},
        {"name": "B", "behaviours": [{"type": "Orbit", "objectToOrbit": "A"}]}]})";
    ASSERT_TRUE(session.reload());
    const std::string reset = session.message().text;
    EXPECT_TRUE(reset.starts_with("Reset cycle.json (2 nodes); 1 warning(s), the first: "))
        << reset;
    session.checkReferenceCycles();
    EXPECT_EQ(session.message().text, reset);
}

TEST(ViewerSession, ASimulationErrorPausesAndIsShown) {
    ViewerSession session = openSolar();
    earthSpinner(session).axis = glm::vec3(0.0f);  // refused by the Spinner: ZeroVector
    session.advance(0.0);
    EXPECT_TRUE(session.time().paused());
    EXPECT_EQ(session.message().kind, MessageKind::Error);
}

}  // namespace
}  // namespace sg::viewer

namespace sg::viewer {
namespace {

TEST(ViewerSession, OpensGltfThroughTheSameLoader) {
    ViewerSession session(kAssets, std::nullopt);
    ASSERT_TRUE(session.open(SG_SOURCE_DIR "/tests/fuzz/corpus/textured_quad.glb"))
        << session.message().text;
    EXPECT_TRUE(session.scene().find("textured_quad/Root/Quad"));
    // No camera in the file: the orbit camera frames the scene.
    EXPECT_TRUE(session.usingOrbitCamera());
}

}  // namespace
}  // namespace sg::viewer
