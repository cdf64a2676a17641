#include "viewer_session.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>
#include <variant>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "arguments.hpp"  // apps/sg: kMaxSimulationSteps, the cap sg dump takes
#include "asset_locator.hpp"
#include "load_viewer_scene.hpp"
#include "picking.hpp"
#include "sg/core/error.hpp"
#include "sg/core/number_text.hpp"
#include "sg/render/scene_frame.hpp"
#include "sg/scene/simulation.hpp"

namespace sg::viewer {

namespace fs = std::filesystem;

namespace {

// The vertical field of view a perspective projection matrix was made with.
float verticalFovOf(const glm::mat4& projection) {
    return projection[1][1] > 0.0f ? 2.0f * std::atan(1.0f / projection[1][1])
                                   : 1.0471976f;  // 60 degrees
}

std::vector<const NodeReference*> lateReferencesOf(Scene& scene) {
    std::vector<const NodeReference*> out;
    for (const Scene::LateReference& late : scene.lateReferences())
        out.push_back(late.reference);
    std::sort(out.begin(), out.end());
    return out;
}

// As scene files warn of it (io/scene_file.cpp), but by behaviour and parameter, which is what
// the inspector shows, rather than by the file's JSON pointer.
std::string describeLateReference(const Scene::LateReference& late) {
    std::string parameterName = "reference";
    for (const Parameter& parameter : late.reader->parameters()) {
        const NodeReference* const* reference = std::get_if<NodeReference*>(&parameter.value);
        if (reference != nullptr && *reference == late.reference)
            parameterName = std::string(parameter.name);
    }
    return std::string(late.reader->typeName()) + " on '" + late.readerNode.path() + "': its " +
           parameterName + " '" + late.reference->node.path() +
           "' is seen a step late: " + late.why();
}

}  // namespace

ViewerSession::ViewerSession(fs::path assetsDir, std::optional<double> fixedStep)
    : assetsDir_(std::move(assetsDir)), time_(fixedStep) {}

bool ViewerSession::open(const fs::path& path) {
    return load(path, false);
}

bool ViewerSession::reload() {
    if (scenePath_.empty()) {
        fail("Nothing to reset: no scene is open");
        return false;
    }
    return load(scenePath_, true);
}

bool ViewerSession::openLectureScene(int index) {
    if (index < 0 || index >= int(kLectureScenes.size()))
        return false;
    if (assetsDir_.empty()) {
        fail("Cannot open " + std::string(kLectureScenes[std::size_t(index)]) +
             ": the assets folder was not found (set SG_ASSETS_DIR)");
        return false;
    }
    return load(assetsDir_ / "scenes" / kLectureScenes[std::size_t(index)], false);
}

bool ViewerSession::load(const fs::path& path, bool keepView) {
    LoadedScene loaded;
    try {
        loaded = loadViewerScene(path);
    } catch (const Error& e) {
        // The file is named once. A loader's own error quotes it as given ("loadSceneFile():
        // cannot open 'x.json': No such file or directory"; escaped where the name has control
        // characters), and is said as it is, as sg says it; a parse error starts with it
        // (sourceName), where the prefix names it instead.
        std::string_view reason = e.what();
        const std::string raw = "'" + path.string() + "'";
        const std::string escaped = "'" + printable(path.string()) + "'";
        if (reason.find(raw) != std::string_view::npos ||
            reason.find(escaped) != std::string_view::npos) {
            fail(std::string(reason));
            return false;
        }
        if (const std::string given = path.string() + ": "; reason.starts_with(given))
            reason.remove_prefix(given.size());
        fail("Could not open " + path.filename().string() + ": " + std::string(reason));
        return false;
    }
    const std::string selectedPath = keepView && selected() ? selected_.path() : std::string();
    // The scene camera in use, by the path the last frame found it at (viewDrawn_: one was drawn
    // since it was chosen), to be looked for in the reloaded file.
    const std::string cameraPath =
        keepView && !orbiting_ && viewDrawn_ ? sceneCamera_ : std::string();
    scene_ = std::make_unique<Scene>(std::move(loaded.scene));
    scenePath_ = path;
    for (fs::path& file : loaded.files) {
        if (std::find(filesRead_.begin(), filesRead_.end(), file) == filesRead_.end())
            filesRead_.push_back(std::move(file));
    }
    ++generation_;
    input_ = Input();
    time_.restart(scene_->time());
    drawing_ = false;  // a new scene: its own draw failures are new
    drawFailure_.clear();
    selected_ = selectedPath.empty() ? Transform() : scene_->find(selectedPath);
    lateReferences_ = lateReferencesOf(*scene_);
    // A camera in use that the reloaded file no longer has is said here, with the selection
    // lost (often the same node), rather than by the next frame, whose error replaced this
    // message: the view goes back to the main camera either way.
    std::string lostCamera;
    if (!cameraPath.empty()) {
        const Transform camera = scene_->find(cameraPath);
        if (!camera || scene_->cameras().find(camera.handle()) == nullptr)
            lostCamera = std::exchange(sceneCamera_, std::string());
    }
    if (!keepView) {
        viewDrawn_ = false;
        sceneCamera_.clear();
        orbiting_ = false;
        if (scene_->cameras().empty())
            startDefaultOrbit();
    }
    std::string text = std::string(keepView ? "Reset " : "Opened ") + path.filename().string() +
                       " (" + std::to_string(scene_->transforms().size()) + " nodes)";
    // A selection the reloaded file no longer has (renamed, removed) is said: the inspector
    // emptying without a word looks like a click that missed. Not an error: the scene loaded.
    if (!selectedPath.empty() && !selected_)
        text += "; the selected '" + selectedPath + "' is not in it any more";
    if (!lostCamera.empty())
        text += "; the camera in use, '" + lostCamera +
                "', is not in it any more: back to the main camera";
    if (!loaded.warnings.empty()) {
        text += "; " + std::to_string(loaded.warnings.size()) +
                " warning(s), the first: " + loaded.warnings.front();
    }
    // An error when the view changed unasked, as the frame that found the camera gone said it.
    if (lostCamera.empty())
        inform(std::move(text));
    else
        fail(std::move(text));
    return true;
}

void ViewerSession::keyDown(Key key) {
    if (const std::optional<ViewerCommand> command = viewerCommandFor(key)) {
        run(*command);
        return;
    }
    input_.press(key);
}

void ViewerSession::keyUp(Key key) {
    input_.release(key);
}

void ViewerSession::playScript(const InputScript& script, double from, double to) {
    for (const InputEvent& event : script.eventsIn(snapStepBoundary(from), snapStepBoundary(to))) {
        switch (event.action) {
            case InputAction::Down:
                keyDown(event.key);
                break;
            case InputAction::Up:
                keyUp(event.key);
                break;
            case InputAction::Tap:
                keyDown(event.key);
                keyUp(event.key);  // Input defers it to the frame's end
                break;
        }
    }
}

void ViewerSession::run(ViewerCommand command) {
    if (const std::optional<int> index = lectureSceneIndex(command)) {
        openLectureScene(*index);
        return;
    }
    switch (command) {
        case ViewerCommand::TogglePause:
            time_.togglePause();
            break;
        case ViewerCommand::SingleStep:
            time_.requestStep();
            break;
        case ViewerCommand::Slower:
            time_.slower();
            break;
        case ViewerCommand::Faster:
            time_.faster();
            break;
        case ViewerCommand::ResetScene:
            reload();
            break;
        case ViewerCommand::FrameSelection:
            frameSelection();
            break;
        case ViewerCommand::ToggleGrid:
            flags_.grid = !flags_.grid;
            break;
        case ViewerCommand::ToggleWireframe:
            flags_.wireframe = !flags_.wireframe;
            break;
        case ViewerCommand::Screenshot:
            screenshotRequested_ = true;
            break;
        case ViewerCommand::ToggleHelp:
            flags_.help = !flags_.help;
            break;
        default:
            break;
    }
}

void ViewerSession::advance(double frameSeconds) {
    if (!scene_)
        return;
    const std::optional<double> next = time_.nextTime(scene_->time(), frameSeconds);
    if (!next)
        return;
    try {
        scene_->stepTo(*next, input_);
    } catch (const Error& e) {
        time_.setPaused(true);
        fail(std::string("Paused: the simulation failed: ") + e.what());
    }
}

void ViewerSession::scrubTo(double time) {
    if (!scene_ || !(time >= 0.0))
        return;
    // The steps sg dump would take to get there, under its cap: a time typed into the slider
    // (1e9 s) ran 1/60 s steps for days. Refused before anything changes, so the scene is kept.
    const bool back = time < scene_->time();
    if ((time - (back ? 0.0 : scene_->time())) / TimeControl::kDefaultStep >
        tool::kMaxSimulationSteps) {
        fail("Refused to scrub to " + numberText(time) + " s: that is more than " +
             std::to_string(static_cast<long long>(tool::kMaxSimulationSteps)) + " steps of " +
             numberText(TimeControl::kDefaultStep) + " s (sg dump's cap); kept the scene at " +
             numberText(scene_->time()) + " s");
        return;
    }
    if (back && !reload())
        return;
    try {
        Input keys;  // keys held now are not replayed from the past
        simulate(*scene_, time, TimeControl::kDefaultStep, nullptr, &keys);
    } catch (const Error& e) {
        fail(std::string("Could not scrub: ") + e.what());
    }
    input_ = Input();
    time_.restart(scene_->time());
}

void ViewerSession::checkReferenceCycles() {
    if (!scene_)
        return;
    std::vector<const NodeReference*> now;
    std::vector<std::string> news;
    for (const Scene::LateReference& late : scene_->lateReferences()) {
        now.push_back(late.reference);
        if (!std::binary_search(lateReferences_.begin(), lateReferences_.end(), late.reference))
            news.push_back(describeLateReference(late));
    }
    std::sort(now.begin(), now.end());
    lateReferences_ = std::move(now);
    if (news.empty())
        return;
    std::string text = "Warning: " + news.front();
    if (news.size() > 1)
        text += " (and " + std::to_string(news.size() - 1) + " more such reference(s))";
    inform(std::move(text));
}

Transform ViewerSession::selected() const {
    return selected_.alive() ? selected_ : Transform();
}

void ViewerSession::select(const Transform& node) {
    selected_ = node;
}

bool ViewerSession::selectPath(std::string_view path) {
    const Transform node = scene_ ? scene_->find(path) : Transform();
    if (!node) {
        fail("No node at path '" + std::string(path) + "'");
        return false;
    }
    selected_ = node;
    return true;
}

void ViewerSession::useSceneCamera(std::string path) {
    orbiting_ = false;
    sceneCamera_ = std::move(path);
}

void ViewerSession::useOrbitCamera() {
    if (orbiting_)
        return;
    if (scene_ && !viewDrawn_) {
        // Nothing of this scene was drawn (its camera cannot be looked through, say), so there
        // is no view to continue from: the one in currentView_ is none or another scene's.
        startDefaultOrbit();
        return;
    }
    // Continue from the view on screen, circling the point in front of it that is as far as
    // the scene's centre (so the scene stays where it was while orbiting starts).
    float pivot = 10.0f;
    if (scene_) {
        const render::BoundingSphere bounds = render::meshBounds(*scene_);
        const glm::mat4 world = glm::inverse(currentView_);
        const glm::vec3 eye(world[3]), forward = -glm::normalize(glm::vec3(world[2]));
        const float along = glm::dot(bounds.center - eye, forward);
        // (Relative to the scene, not in units: a scene 1e-5 across is as good as any. A centre
        // behind the eye, at it, or closer than a millionth of the scene's radius is no pivot:
        // the orbit would circle the eye itself, and the zoom, which multiplies the distance,
        // would take dozens of wheel steps to get anywhere.)
        pivot = along > 1e-6f * bounds.radius && along > 0.0f ? along : 2.0f * bounds.radius;
    }
    orbit_ = OrbitCamera::fromView(currentView_, pivot, currentFov_);
    orbiting_ = true;
}

void ViewerSession::setCurrentView(const glm::mat4& view, float verticalFov, float aspect) {
    currentView_ = view;
    currentFov_ = verticalFov;
    aspect_ = aspect;
}

void ViewerSession::frameSelection() {
    if (!scene_)
        return;
    useOrbitCamera();
    if (const Transform node = selected()) {
        orbit_.frame(render::meshBounds(*scene_, node), aspect_);
    } else {
        frameAll();
    }
}

void ViewerSession::applyCameraOption(const std::string& camera, glm::ivec2 size) {
    if (camera != "orbit") {
        if (!camera.empty())
            useSceneCamera(camera);
        return;
    }
    if (scene_ && !orbiting_) {
        // The scene camera's view, which the orbit camera continues from. A scene camera that
        // cannot be drawn with has none: the orbit camera starts as in a scene without cameras
        // (the scene camera's error is for when it is chosen, not for this view).
        try {
            flattenCurrent(size);
            setCurrentView(scratch_.frame.view, verticalFovOf(scratch_.frame.projection),
                           float(size.x) / float(size.y));
            viewDrawn_ = true;
        } catch (const std::exception&) {
            startDefaultOrbit();
        }
    }
    frameSelection();
}

void ViewerSession::startDefaultOrbit() {
    orbit_ = OrbitCamera();
    orbit_.yaw = 0.0f;
    orbit_.pitch = 0.5235988f;  // 30 degrees above, as flattenScene's framing camera
    orbiting_ = true;
    frameAll();
}

void ViewerSession::flattenCurrent(glm::ivec2 size) {
    const std::string camera = orbiting_ ? std::string() : sceneCamera_;
    // The orbit camera sets the view itself: no scene camera (one that cannot be looked through
    // must not stop it) and no framing camera (a pass over every mesh a frame, and none for a
    // scene whose bounds are beyond float's range).
    render::flattenScene(
        *scene_, {.camera = camera, .width = size.x, .height = size.y, .noCamera = orbiting_},
        scratch_);
    if (orbiting_) {
        scratch_.frame.view = orbit_.view();
        scratch_.frame.projection = orbit_.projection(float(size.x) / float(size.y));
    }
    scratch_.frame.wireframe = flags_.wireframe;
}

bool ViewerSession::flatten(glm::ivec2 size, render::SceneFrame& out) {
    if (!scene_)
        return false;
    size = glm::max(size, glm::ivec2(1));
    drawSize_ = size;
    const auto cannotDraw = [this](const char* what) {
        drawing_ = false;
        if (drawFailure_ != what) {  // said once, not every frame
            drawFailure_ = what;
            time_.setPaused(true);
            fail(std::string("Paused: the scene cannot be drawn: ") + what);
        }
        return false;
    };
    try {
        flattenCurrent(size);
    } catch (const std::exception& e) {
        if (orbiting_ || sceneCamera_.empty())
            return cannotDraw(e.what());
        // A camera that is gone, never was, or cannot be drawn with: back to the main one.
        fail("Camera '" + std::exchange(sceneCamera_, std::string()) + "': " + e.what());
        try {
            flattenCurrent(size);
        } catch (const std::exception& again) {
            return cannotDraw(again.what());
        }
    }
    std::swap(out, scratch_);
    // A camera asked for by name (--camera "Main Camera") or as "/Rig/Cam" is held by the path
    // it found, which the Camera menu and the status bar compare and show.
    if (!orbiting_ && !sceneCamera_.empty())
        sceneCamera_ = out.cameraPath;
    drawing_ = true;
    viewDrawn_ = true;
    drawFailure_.clear();
    setCurrentView(out.frame.view, verticalFovOf(out.frame.projection),
                   float(size.x) / float(size.y));
    return true;
}

std::optional<std::string> ViewerSession::drawProblem() {
    if (!scene_ || !drawing_)
        return std::nullopt;
    try {
        flattenCurrent(drawSize_);
    } catch (const std::exception& e) {
        return std::string(e.what());
    }
    return std::nullopt;
}

void ViewerSession::frameAll() {
    orbit_.frame(render::meshBounds(*scene_), aspect_);
}

bool ViewerSession::takeScreenshotRequest() {
    return std::exchange(screenshotRequested_, false);
}

void ViewerSession::inform(std::string text) {
    message_ = {std::move(text), MessageKind::Info, message_.serial + 1};
}

void ViewerSession::fail(std::string text) {
    message_ = {std::move(text), MessageKind::Error, message_.serial + 1};
}

}  // namespace sg::viewer
