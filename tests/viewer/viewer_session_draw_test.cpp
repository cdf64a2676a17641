// The session's flatten(): a scene that cannot be drawn (an edit, or a behaviour, took a number
// out of range) never throws out of it, says why, naming the real cause, once, and pauses; a
// scene camera that cannot be used gives way to the main one; drawProblem() tells the inspector
// which edits to take back; --camera orbit starts from the scene camera's pose.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>

#include <glm/trigonometric.hpp>

#include "orbit_camera.hpp"
#include "support/temp_folder.hpp"
#include "viewer_session.hpp"

namespace sg::viewer {
namespace {

const std::filesystem::path kDrawAssets = SG_SOURCE_DIR "/assets";
const glm::ivec2 kDrawSize(1280, 720);

ViewerSession openSolarToDraw() {
    ViewerSession session(kDrawAssets, 1.0 / 64.0);
    EXPECT_TRUE(session.openLectureScene(2));
    return session;
}

CameraComponent& mainCameraOf(ViewerSession& session) {
    return *session.scene().cameras().find(session.scene().find("Main Camera").handle());
}

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

TEST(ViewerSessionDraw, ALensThatCannotDrawPausesAndSaysWhyWithoutThrowing) {
    ViewerSession session = openSolarToDraw();
    render::SceneFrame frame;
    ASSERT_TRUE(session.flatten(kDrawSize, frame));
    const glm::mat4 drawnView = frame.frame.view;
    const std::size_t items = frame.items.size();
    for (const float fov : {0.0f, glm::radians(180.0f)}) {
        mainCameraOf(session).verticalFov = fov;
        EXPECT_FALSE(session.flatten(kDrawSize, frame));
        EXPECT_EQ(session.message().kind, MessageKind::Error);
        EXPECT_TRUE(contains(session.message().text, "camera 'Main Camera': perspective()"))
            << session.message().text;
        EXPECT_FALSE(contains(session.message().text, "Camera ''")) << session.message().text;
        EXPECT_TRUE(session.time().paused());
        // The last frame that drew is still there, whole.
        EXPECT_EQ(frame.frame.view, drawnView);
        EXPECT_EQ(frame.frame.items.size(), items);
        EXPECT_EQ(frame.frame.items.data(), frame.items.data());
    }
    mainCameraOf(session).verticalFov = glm::radians(60.0f);
    EXPECT_TRUE(session.flatten(kDrawSize, frame));
}

TEST(ViewerSessionDraw, AFailureIsSaidOnceNotEveryFrame) {
    ViewerSession session = openSolarToDraw();
    render::SceneFrame frame;
    session.scene().find("SimpleSolar/Sun").setLocalScale(glm::vec3(3e38f));
    session.scene().find("SimpleSolar/Sun/SunObject").setLocalScale(glm::vec3(2.0f));
    EXPECT_FALSE(session.flatten(kDrawSize, frame));
    const ViewerMessage first = session.message();
    EXPECT_TRUE(contains(first.text, "the world matrix of 'SimpleSolar/Sun/SunObject'"))
        << first.text;
    EXPECT_FALSE(session.flatten(kDrawSize, frame));
    EXPECT_EQ(session.message().serial, first.serial);
}

TEST(ViewerSessionDraw, ANamedCameraThatCannotBeUsedGivesWayToTheMainOne) {
    ViewerSession session = openSolarToDraw();
    render::SceneFrame frame;
    session.useSceneCamera("Nope");
    EXPECT_TRUE(session.flatten(kDrawSize, frame));
    EXPECT_EQ(session.sceneCamera(), "");
    EXPECT_EQ(frame.cameraPath, "Main Camera");
    EXPECT_TRUE(contains(session.message().text, "Camera 'Nope': flattenScene(): no camera"))
        << session.message().text;
    EXPECT_FALSE(session.time().paused());
    // When the main camera cannot draw either, that is said, and nothing throws.
    session.useSceneCamera("Nope");
    mainCameraOf(session).verticalFov = 0.0f;
    EXPECT_FALSE(session.flatten(kDrawSize, frame));
    EXPECT_TRUE(contains(session.message().text, "camera 'Main Camera'")) << session.message().text;
}

TEST(ViewerSessionDraw, DrawProblemNamesWhatAnEditBrokeAndLetsAFixThrough) {
    ViewerSession session = openSolarToDraw();
    render::SceneFrame frame;
    EXPECT_FALSE(session.drawProblem()) << "nothing drawn yet: nothing to compare with";
    ASSERT_TRUE(session.flatten(kDrawSize, frame));
    EXPECT_FALSE(session.drawProblem());
    Transform camera = session.scene().find("Main Camera");
    camera.setLocalScale({0.0f, 1.0f, 1.0f});  // a singular view
    const std::optional<std::string> problem = session.drawProblem();
    ASSERT_TRUE(problem);
    EXPECT_TRUE(contains(*problem, "Main Camera")) << *problem;
    // While the scene does not draw, edits are not held against it: one of them may mend it.
    EXPECT_FALSE(session.flatten(kDrawSize, frame));
    EXPECT_FALSE(session.drawProblem());
    camera.setLocalScale(glm::vec3(1.0f));
    EXPECT_TRUE(session.flatten(kDrawSize, frame));
}

TEST(ViewerSessionDraw, AnUndrawableOrbitViewIsAFailureToo) {
    ViewerSession session = openSolarToDraw();
    render::SceneFrame frame;
    session.useOrbitCamera();
    session.scene().lights().find(session.scene().find("Directional Light").handle())->intensity =
        std::numeric_limits<float>::infinity();
    EXPECT_FALSE(session.flatten(kDrawSize, frame));
    EXPECT_TRUE(contains(session.message().text, "Directional Light")) << session.message().text;
}

TEST(ViewerSessionDraw, TheOrbitOptionStartsFromTheSceneCamerasPose) {
    ViewerSession reference = openSolarToDraw();
    render::SceneFrame frame;
    ASSERT_TRUE(reference.flatten(kDrawSize, frame));
    const OrbitCamera expected = OrbitCamera::fromView(frame.frame.view, 1.0f, 1.0f);
    ASSERT_GT(std::abs(expected.pitch), 0.1f) << "simple_solar's camera looks down";

    ViewerSession session = openSolarToDraw();
    session.applyCameraOption("orbit", kDrawSize);
    EXPECT_TRUE(session.usingOrbitCamera());
    EXPECT_NEAR(session.orbit().yaw, expected.yaw, 1e-5f);
    EXPECT_NEAR(session.orbit().pitch, expected.pitch, 1e-5f);
    EXPECT_NEAR(session.orbit().verticalFov, mainCameraOf(session).verticalFov, 1e-5f);

    ViewerSession named = openSolarToDraw();
    named.applyCameraOption("Main Camera", kDrawSize);
    EXPECT_FALSE(named.usingOrbitCamera());
    EXPECT_EQ(named.sceneCamera(), "Main Camera");
}

// Home on a file that lost the selected node, which was also the camera in use: both are said.
// The next frame's "Camera 'Rig/Cam': ... no camera" replaced the load's message, so the lost
// selection went unsaid.
TEST(ViewerSessionDraw, AResetThatLosesTheCameraInUseSaysSoWithTheSelection) {
    const sg::test::TempFolder dir("viewer_lost_camera");
    const std::filesystem::path file = dir / "rig.json";
    std::ofstream(file) << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "Main Camera", "position": [0, 0, 5], "camera": {}},
        {"name": "Rig", "children": [{"name": "Cam", "position": [0, 0, 9], "camera": {}}]}]})";
    ViewerSession session(kDrawAssets, 1.0 / 64.0);
    ASSERT_TRUE(session.open(file)) << session.message().text;
    ASSERT_TRUE(session.selectPath("Rig/Cam"));
    session.useSceneCamera("Rig/Cam");
    render::SceneFrame frame;
    ASSERT_TRUE(session.flatten(kDrawSize, frame));
    std::ofstream(file) << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "Main Camera", "position": [0, 0, 5], "camera": {}}, {"name": "Rig"}]})";
    ASSERT_TRUE(session.reload());
    EXPECT_TRUE(session.sceneCamera().empty());
    ASSERT_TRUE(session.flatten(kDrawSize, frame));
    EXPECT_EQ(frame.cameraPath, "Main Camera");
    EXPECT_EQ(session.message().kind, MessageKind::Error);
    EXPECT_EQ(session.message().text,
              "Reset rig.json (2 nodes); the selected 'Rig/Cam' is not in it any more; the camera "
              "in use, 'Rig/Cam', is not in it any more: back to the main camera");
    // A camera the file still has stays in use, and nothing is said of it.
    session.useSceneCamera("Main Camera");
    ASSERT_TRUE(session.flatten(kDrawSize, frame));
    ASSERT_TRUE(session.reload());
    EXPECT_EQ(session.sceneCamera(), "Main Camera");
    EXPECT_EQ(session.message().text, "Reset rig.json (2 nodes)");
    EXPECT_EQ(session.message().kind, MessageKind::Info);
}

// A scene camera under a world scale whose inverse is beyond float (1e-39) loads, and cannot be
// looked through; the orbit camera, which does not need it, draws the scene all the same, chosen
// after the failure (the first drag) or from the start (--camera orbit, with nothing to report),
// and starts from its default place, there being no view of the scene to continue from. Before,
// every frame failed on that camera.
TEST(ViewerSessionDraw, TheOrbitCameraDrawsASceneWhoseCameraCannotBeLookedThrough) {
    const sg::test::TempFolder dir("viewer_speck_camera");
    std::ofstream(dir / "speck.json") << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "Box", "mesh": {"shape": "cube"}},
        {"name": "Speck", "scale": 1e-39, "children": [{"name": "Cam", "camera": {}}]}]})";
    ViewerSession session(kDrawAssets, 1.0 / 64.0);
    ASSERT_TRUE(session.open(dir / "speck.json")) << session.message().text;
    render::SceneFrame frame;
    EXPECT_FALSE(session.flatten(kDrawSize, frame));
    EXPECT_EQ(session.message().text,
              "Paused: the scene cannot be drawn: flattenScene(): camera 'Speck/Cam': "
              "viewFromCameraWorld(): the camera's world matrix scales by so little that its "
              "inverse is beyond float's range");
    session.useOrbitCamera();  // the first drag, with no view of the scene to continue from
    EXPECT_NEAR(session.orbit().pitch, glm::radians(30.0f), 1e-6f);  // from the default place
    ASSERT_TRUE(session.flatten(kDrawSize, frame)) << session.message().text;
    EXPECT_EQ(frame.items.size(), 1u);
    EXPECT_EQ(frame.cameraPath, "");

    ViewerSession orbit(kDrawAssets, 1.0 / 64.0);
    ASSERT_TRUE(orbit.open(dir / "speck.json"));
    orbit.applyCameraOption("orbit", kDrawSize);
    EXPECT_TRUE(orbit.usingOrbitCamera());
    EXPECT_FALSE(orbit.time().paused());
    EXPECT_EQ(orbit.message().text, "Opened speck.json (3 nodes)");
    EXPECT_NEAR(orbit.orbit().pitch, glm::radians(30.0f), 1e-6f);
    ASSERT_TRUE(orbit.flatten(kDrawSize, frame)) << orbit.message().text;
    EXPECT_EQ(frame.items.size(), 1u);
}

// A cube scaled 2e38, seen from a scene camera: its bounds are beyond float's range, so no
// framing camera can be made for it, and the orbit camera, which sets its own view, draws it
// all the same. Before, every orbiting frame failed on the framing camera it did not use.
TEST(ViewerSessionDraw, TheOrbitCameraDrawsASceneBeyondTheFramingCamerasRange) {
    const sg::test::TempFolder dir("viewer_huge_cube");
    std::ofstream(dir / "huge.json") << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "Big", "scale": 2e38, "mesh": {"shape": "cube"}},
        {"name": "Cam", "position": [0, 0, 50], "camera": {}}]})";
    ViewerSession session(kDrawAssets, 1.0 / 64.0);
    ASSERT_TRUE(session.open(dir / "huge.json")) << session.message().text;
    session.applyCameraOption("orbit", kDrawSize);
    ASSERT_TRUE(session.usingOrbitCamera());
    render::SceneFrame frame;
    for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(session.flatten(kDrawSize, frame)) << session.message().text;
        EXPECT_EQ(frame.items.size(), 1u);
        EXPECT_EQ(frame.cameraPath, "");
        EXPECT_EQ(frame.frame.view, session.orbit().view());
    }
}

// The first drag circles the point in front of the camera at the scene's depth, whatever the
// scene's size: in a scene 1e-5 wide, seen from 4e-5 away, it used to circle a point 1 unit away,
// flinging the scene out of the view.
TEST(ViewerSessionDraw, TheOrbitCameraCirclesATinySceneFromTheSceneCamera) {
    const sg::test::TempFolder dir("viewer_tiny_scene");
    std::ofstream(dir / "tiny.json") << R"({"format": "sg-scene", "version": 1, "nodes": [
        {"name": "Cam", "position": [0, 0, 4e-5], "camera": {"fov": 60, "near": 1e-6, "far": 1}},
        {"name": "Box", "scale": [1e-5, 1e-5, 1e-5], "mesh": {"shape": "cube"}}]})";
    ViewerSession session(kDrawAssets, 1.0 / 64.0);
    ASSERT_TRUE(session.open(dir / "tiny.json")) << session.message().text;
    render::SceneFrame frame;
    ASSERT_TRUE(session.flatten(kDrawSize, frame));
    session.useOrbitCamera();
    EXPECT_NEAR(session.orbit().distance, 4e-5f, 1e-9f);
    EXPECT_NEAR(glm::length(session.orbit().target), 0.0f, 1e-9f);
}

// The pivot is the scene's centre in front of the camera, however close (a camera inside a big
// box circles the point 0.9 ahead of it); a centre at the eye up to 1e-30 is none, and the orbit
// then circles a point two radii ahead rather than (nearly) the eye.
TEST(ViewerSessionDraw, TheOrbitPivotIsTheScenesCentreUnlessItIsAtTheEye) {
    const struct {
        const char* cameraPosition;
        const char* boxScale;
        float distance;
    } rows[] = {
        {"[0, 0, 0.9]", "[2000, 2000, 2000]", 0.9f},
        {"[0, 0, 1e-30]", "[1, 1, 1]", 2.0f * 0.5f * std::sqrt(3.0f)},
    };
    for (const auto& row : rows) {
        SCOPED_TRACE(row.cameraPosition);
        const sg::test::TempFolder dir("viewer_pivot");
        std::ofstream(dir / "pivot.json")
            << std::string(R"({"format": "sg-scene", "version": 1, "nodes": [
            {"name": "Cam", "position": )") +
                   row.cameraPosition + R"(, "camera": {"fov": 60}},
            {"name": "Box", "scale": )" +
                   row.boxScale + R"(, "mesh": {"shape": "cube"}}]})";
        ViewerSession session(kDrawAssets, 1.0 / 64.0);
        ASSERT_TRUE(session.open(dir / "pivot.json")) << session.message().text;
        render::SceneFrame frame;
        ASSERT_TRUE(session.flatten(kDrawSize, frame));
        session.useOrbitCamera();
        EXPECT_NEAR(session.orbit().distance, row.distance, 1e-4f * row.distance);
    }
}

}  // namespace
}  // namespace sg::viewer
