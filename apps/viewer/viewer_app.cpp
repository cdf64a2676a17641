#include "viewer_app.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include <imgui.h>
#include <glm/trigonometric.hpp>

#define GLFW_INCLUDE_NONE  // the key and action codes only
#include <GLFW/glfw3.h>

#include "glfw_window.hpp"
#include "imgui_layer.hpp"
#include "panel_layout.hpp"
#include "panels.hpp"
#include "render_size.hpp"
#include "screenshot.hpp"
#include "sg/core/error.hpp"
#include "sg/core/number_text.hpp"
#include "sg/io/input_script.hpp"
#include "sg/io/scene_dump.hpp"
#include "sg/io/whole_file.hpp"
#include "sg/render/gl_functions.hpp"
#include "sg/render/renderer.hpp"
#include "sg/render/scene_frame.hpp"
#include "view_mouse.hpp"
#include "view_target.hpp"
#include "viewer_session.hpp"

namespace sg::viewer {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kOk = 0;
constexpr int kFailed = 1;
constexpr int kUsage = 2;
// Frames left out of --stats: the first ones build the font atlas, compile the UI's shaders and
// warm the caches, which says nothing about the cost of a frame.
constexpr long long kWarmupFrames = 5;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// SIGINT (Ctrl+C in the terminal) or SIGTERM asks an interactive run to close its window, as
// File > Quit does, so that it ends with its exit status and --stats. A second one ends it at
// once (the handler puts the default back).
volatile std::sig_atomic_t closeSignalled = 0;

void onCloseSignal(int number) {
    closeSignalled = 1;
    std::signal(number, SIG_DFL);
}

void closeOnSignals() {
    std::signal(SIGINT, onCloseSignal);
    std::signal(SIGTERM, onCloseSignal);
}

class App {
  public:
    App(const ViewerOptions& options, const fs::path& assets)
        : options_(options),
          session_(assets, options.scripted() ? std::optional<double>(
                                                    options.dt.value_or(TimeControl::kDefaultStep))
                                              : std::nullopt) {}

    int run() {
        if (!options_.scripted())
            closeOnSignals();
        if (options_.script)
            script_ = InputScript::load(*options_.script);
        const fs::path scene = options_.scene.empty() ? fs::path() : fs::path(options_.scene);
        const bool opened = scene.empty() ? session_.openLectureScene(int(kDefaultLectureScene))
                                          : session_.open(scene);
        if (!opened && options_.scripted())
            throw Error(ErrorCode::IoError, session_.message().text);
        // Known only now that the scene has loaded, and said before any window opens.
        if (options_.scripted())
            checkOutputsAreNotRead(options_, session_.filesRead());
        if (!opened) {
            // The window still opens, with the error in its status bar (and keys 1-4 or a
            // dropped file to go on with), but the terminal hears of it too, and the exit
            // status says it at the end.
            std::fprintf(stderr, "sgview: %s\n", printable(session_.message().text).c_str());
            startFailed_ = true;
        }

        WindowSettings settings;
        settings.width = options_.size.width;
        settings.height = options_.size.height;
        settings.visible = !options_.scripted();
        settings.vsync = !options_.scripted();
        GlfwWindow window(settings);
        window.onKey = [this](int key, int action) { onKey(key, action); };
        window.onDrop = [this](const std::vector<std::string>& paths) { onDrop(paths); };
        const gl::Functions gl(&GlfwWindow::getProcAddress);
        glm::ivec2 size = window.framebufferSize();
        render::Renderer renderer(&GlfwWindow::getProcAddress, 1, 1);  // sized by fitRenderer()
        maxRenderSide_ = renderer.maxSize();
        ImGuiLayer ui(window.handle(), window.uiScale());
        applyStartOptions(window, ui.uiScale());

        const long long frames = options_.frames.value_or(-1);
        std::uint64_t titleGeneration = 0;
        Clock::time_point last = Clock::now();
        for (long long n = 0; frames < 0 || n < frames; ++n) {
            GlfwWindow::pollEvents();
            if (window.shouldClose() || panels_.quit || closeSignalled != 0)
                break;
            const Clock::time_point start = Clock::now();
            const double seconds = std::chrono::duration<double>(start - last).count();
            last = start;
            size = window.framebufferSize();
            if (size.x <= 0 || size.y <= 0) {
                GlfwWindow::waitEvents(0.1);  // minimized: nothing to draw
                continue;
            }
            if (session_.sceneGeneration() != titleGeneration) {
                titleGeneration = session_.sceneGeneration();
                window.setTitle("sgview - " + session_.scenePath().filename().string());
            }

            ui.begin(options_.scripted() ? options_.dt.value_or(TimeControl::kDefaultStep)
                                         : std::optional<double>(),
                     options_.scripted());
            const glm::vec2 display = displaySize(window);
            if (options_.scripted()) {
                const double dt = options_.dt.value_or(TimeControl::kDefaultStep);
                if (script_)
                    session_.playScript(*script_, double(n) * dt, double(n + 1) * dt);
            } else {
                // The frame on screen, where it is on screen.
                handleViewMouse(session_, lastView_, lastProjection_, viewRect_);
            }
            session_.advance(seconds);
            // Where this frame goes: keys and the mouse may have changed the UI or the scene.
            viewRect_ = viewRect(display, size, panelMetrics(ui.uiScale()), viewSurround(session_));
            const glm::ivec2 viewSize = fitRenderer(renderer, viewRect_.pixelSize);
            const bool haveFrame = flatten(viewSize);
            PanelContext context{session_,
                                 sceneFrame_.frame,
                                 display,
                                 viewRect_,
                                 renderer.lastStats(),
                                 timings_,
                                 renderer.glRenderer(),
                                 options_.scripted(),
                                 ui.uiScale()};
            drawPanels(context, panels_);
            shownMessageSerial_ = session_.message().serial;
            ui.finish();
            const double cpuMs = millisecondsSince(start);

            if (haveFrame && drawFrame(renderer))
                presentView(gl, renderer, viewRect_, size);
            else
                clearWindow(gl, size);
            ui.draw();
            if (session_.takeScreenshotRequest())
                takeScreenshot(gl, size, std::nullopt);
            if (options_.scripted())
                reportNewError(n);
            if (frames >= 0 && n == frames - 1)
                finishScriptedRun(gl, size);
            window.swapBuffers();
            if (n >= kWarmupFrames) {
                timings_.cpuMs.add(cpuMs);
                timings_.frameMs.add(millisecondsSince(start));
            }
        }
        if (options_.stats)
            printStats(size, renderer);
        return scriptedRunFailed_ || startFailed_ ? kFailed : kOk;
    }

  private:
    void onKey(int glfwKey, int action) {
        const std::optional<Key> key = keyFromGlfw(glfwKey);
        if (!key)
            return;
        if (action == GLFW_PRESS) {
            // Keys typed into a field (or while a slider is held) are the UI's.
            const ImGuiIO& io = ImGui::GetIO();
            if (io.WantCaptureKeyboard || io.WantTextInput)
                return;
            session_.keyDown(*key);
        } else if (action == GLFW_RELEASE) {
            session_.keyUp(*key);
        }
    }

    void onDrop(const std::vector<std::string>& paths) {
        if (paths.empty())
            return;
        session_.open(paths.front());
        if (paths.size() > 1 && session_.message().kind == MessageKind::Info)
            session_.inform(session_.message().text + " (only the first dropped file opens)");
    }

    static glm::vec2 displaySize(const GlfwWindow& window) {
        const glm::ivec2 size = window.windowSize();
        return {float(std::max(size.x, 1)), float(std::max(size.y, 1))};
    }

    void applyStartOptions(const GlfwWindow& window, float uiScale) {
        if (options_.noUi)
            session_.flags().ui = false;
        // The view the first frame will have, which the orbit camera frames the scene for.
        viewRect_ = viewRect(displaySize(window), window.framebufferSize(), panelMetrics(uiScale),
                             viewSurround(session_));
        session_.setCurrentView(glm::mat4(1.0f), glm::radians(60.0f), viewRect_.aspect());
        // A path the scene lacks fails a scripted run as an unknown --camera does: said now,
        // and the run goes on to write its screenshot and dump.
        if (!options_.select.empty() && session_.hasScene() &&
            !session_.selectPath(options_.select) && options_.scripted()) {
            reportNewError(0);
        }
        session_.applyCameraOption(options_.camera, viewRect_.pixelSize);
    }

    // Sizes the renderer for a view of `wanted` pixels and returns the size it draws at: that,
    // or the largest size it can draw (render_size.hpp), said in the status bar. A size the
    // renderer still refuses (the driver out of memory) leaves it at the size it had (resize()
    // keeps that), said once: the frame is shown scaled either way, and the viewer goes on.
    glm::ivec2 fitRenderer(render::Renderer& renderer, glm::ivec2 wanted) {
        const glm::ivec2 drawable = drawableSize(wanted, maxRenderSide_);
        const glm::ivec2 current(renderer.width(), renderer.height());
        if (drawable == current || drawable == refusedSize_)
            return current;
        try {
            renderer.resize(drawable.x, drawable.y);
        } catch (const Error& e) {
            refusedSize_ = drawable;
            sayAfterUnseen(std::string("Cannot draw the view at its size: ") + e.what() +
                               "; drawn at " + std::to_string(current.x) + "x" +
                               std::to_string(current.y) + " and shown scaled",
                           MessageKind::Error);
            return current;
        }
        refusedSize_ = glm::ivec2(0);
        if (drawable != wanted)
            sayAfterUnseen(scaledViewNote(wanted, drawable), MessageKind::Info);
        return drawable;
    }

    // Says `text` in the status bar after the message there when that one has not been on screen
    // yet, rather than in its place: a view too big on the first frame replaced "Opened x.json
    // (...; 2 warning(s) ...)" before it was ever seen. An error either way stays an error.
    void sayAfterUnseen(std::string text, MessageKind kind) {
        const ViewerMessage& current = session_.message();
        if (current.serial != shownMessageSerial_ && !current.text.empty()) {
            text = current.text + "; " + text;
            if (current.kind == MessageKind::Error)
                kind = MessageKind::Error;
        }
        if (kind == MessageKind::Error)
            session_.fail(std::move(text));
        else
            session_.inform(std::move(text));
    }

    // The scene as the camera in use sees it; false when there is nothing to draw (no scene, or
    // one that cannot be drawn: the session says why and sceneFrame_ keeps the last frame).
    bool flatten(const glm::ivec2& size) {
        if (!session_.flatten(size, sceneFrame_))
            return false;
        lastView_ = sceneFrame_.frame.view;
        lastProjection_ = sceneFrame_.frame.projection;
        return true;
    }

    // False when the renderer refused the frame (it checks before it draws), with the error in
    // the status bar once.
    bool drawFrame(render::Renderer& renderer) {
        try {
            renderer.render(sceneFrame_.frame);
            renderFailure_.clear();
            return true;
        } catch (const std::exception& e) {
            if (renderFailure_ != e.what()) {
                renderFailure_ = e.what();
                session_.fail(std::string("Cannot draw the scene: ") + e.what());
            }
            return false;
        }
    }

    void takeScreenshot(const gl::Functions& gl, const glm::ivec2& size,
                        std::optional<fs::path> path) {
        try {
            const std::string stem =
                session_.hasScene() ? session_.scenePath().stem().string() : "empty";
            const fs::path target = path ? *path : nextScreenshotPath(fs::current_path(), stem);
            writePng(target, readWindowPixels(gl, size.x, size.y), MissingFolders::Create);
            session_.inform("Screenshot saved to " + fs::absolute(target).string());
            std::printf("sgview: wrote %s (%dx%d)\n", printable(target.string()).c_str(), size.x,
                        size.y);
        } catch (const Error& e) {
            session_.fail(std::string("Screenshot failed: ") + e.what());
            if (path)
                throw;  // a scripted run's screenshot is its result
        }
    }

    void finishScriptedRun(const gl::Functions& gl, const glm::ivec2& size) {
        // Again, for the scenes the script opened since (keys 1-4, Home).
        checkOutputsAreNotRead(options_, session_.filesRead());
        if (options_.screenshot)
            takeScreenshot(gl, size, fs::path(*options_.screenshot));
        if (options_.dump) {
            if (!session_.hasScene())
                throw Error(ErrorCode::NotFound, "--dump: no scene is open");
            const std::string json = dumpSceneJson(session_.scene());
            writeWholeFile(*options_.dump, std::as_bytes(std::span(json)), "--dump",
                           MissingFolders::Create);
            std::printf("sgview: wrote %s (t = %s s)\n", printable(*options_.dump).c_str(),
                        numberText(session_.scene().time()).c_str());
        }
    }

    // A scripted run has no one to read the status bar: an error it meets goes to stderr, once,
    // and makes the run exit 1 (its screenshot and dump are still written). What sgview prints
    // goes through printable(), as sg's messages do: a file named with an ESC drove the terminal.
    void reportNewError(long long frame) {
        const ViewerMessage& message = session_.message();
        if (message.kind != MessageKind::Error || message.serial == reportedErrorSerial_)
            return;
        reportedErrorSerial_ = message.serial;
        scriptedRunFailed_ = true;
        std::fprintf(stderr, "sgview: frame %lld (t = %s s): %s\n", frame,
                     numberText(session_.hasScene() ? session_.scene().time() : 0.0).c_str(),
                     printable(message.text).c_str());
    }

    void printStats(const glm::ivec2& size, const render::Renderer& renderer) const {
        if (timings_.cpuMs.count() == 0) {
            std::printf("sgview: no frames measured (the first %lld are left out)\n",
                        kWarmupFrames);
            return;
        }
        std::printf(
            "sgview: %llu frames at %dx%d (%s)\n"
            "  update + UI (CPU): mean %.3f ms, median %.3f, 95%% %.3f, max %.3f\n"
            "  whole frame:       mean %.3f ms, median %.3f, 95%% %.3f, max %.3f\n",
            static_cast<unsigned long long>(timings_.cpuMs.count()), size.x, size.y,
            renderer.glRenderer().c_str(), timings_.cpuMs.mean(), timings_.cpuMs.percentile(0.5),
            timings_.cpuMs.percentile(0.95), timings_.cpuMs.max(), timings_.frameMs.mean(),
            timings_.frameMs.percentile(0.5), timings_.frameMs.percentile(0.95),
            timings_.frameMs.max());
    }

    const ViewerOptions& options_;
    ViewerSession session_;
    std::optional<InputScript> script_;
    PanelState panels_;
    render::SceneFrame sceneFrame_;
    glm::mat4 lastView_{1.0f};
    glm::mat4 lastProjection_{1.0f};
    ViewRect viewRect_;                     // where the frame on screen is (panel_layout.hpp)
    FrameTimings timings_{options_.stats};  // percentiles only for --stats
    std::string renderFailure_;             // what the renderer last refused, said once
    int maxRenderSide_ = 0;                 // the driver's limit (render_size.hpp)
    glm::ivec2 refusedSize_{0};             // a size Renderer::resize() refused, not tried again
    std::uint64_t reportedErrorSerial_ = 0;
    std::uint64_t shownMessageSerial_ = 0;  // the message the status bar last drew
    bool scriptedRunFailed_ = false;
    bool startFailed_ = false;  // the scene to open at the start did not open
};

}  // namespace

int runViewer(const ViewerOptions& options, const AssetSearch& search) {
    if (const std::string problem = environmentProblem(search); !problem.empty())
        std::fprintf(stderr, "sgview: warning: %s\n", printable(problem).c_str());
    try {
        App app(options, findAssetsDir(search));
        return app.run();
    } catch (const Error& e) {
        if (isUsageError(e)) {  // as main() reports those of the command line
            std::fprintf(stderr, "sgview: %s (see sgview --help)\n", printable(e.what()).c_str());
            return kUsage;
        }
        std::fprintf(stderr, "sgview: %s\n", printable(e.what()).c_str());
        return kFailed;
    }
}

}  // namespace sg::viewer
