// apps/viewer/viewer_options.hpp: sgview's command line.
//
// Interactive: `sgview [SCENE] [--size WxH] [--camera NAME] [--select PATH]`. Scripted, for tests
// and batch pictures: `--frames N` runs N frames at a fixed step and exits, playing `--script`,
// then writing `--screenshot` and `--dump`. Usage mistakes throw sg::Error(InvalidArgument) with
// a message for "sgview: <message> (see sgview --help)"; main() exits 2 on them.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sg/core/error.hpp"

namespace sg::viewer {

extern const std::string_view kViewerHelp;

struct WindowSize {
    int width = 1280;
    int height = 720;
};

struct ViewerOptions {
    std::string scene;   // empty: the default lecture scene
    WindowSize size;     // of the window's drawable area, pixels
    std::string camera;  // a scene camera's path or name, or "orbit"; empty: the main camera
    std::string select;  // a node path to select at the start
    bool noUi = false;   // the view only: no menu, panels or status bar
    bool stats = false;
    bool help = false;
    // Scripted mode.
    std::optional<long long> frames;
    std::optional<double> dt;
    std::optional<std::string> script;
    std::optional<std::string> screenshot;
    std::optional<std::string> dump;

    bool scripted() const { return frames.has_value(); }
};

inline constexpr long long kMaxScriptedFrames = 1'000'000;

ViewerOptions parseViewerOptions(std::span<const std::string_view> args);

// The check parseViewerOptions() cannot make: that neither --dump nor --screenshot names one of
// `files`, what the scenes of the run read (LoadedScene::files: a model's textures and
// buffers), which are known only once a scene has loaded. Throws a usage error (isUsageError())
// "--screenshot 'tex.png' is a file the scene reads ('models/tex.png'): writing it would
// destroy the input".
void checkOutputsAreNotRead(const ViewerOptions& options,
                            const std::vector<std::filesystem::path>& files);
// Whether `error` is a usage mistake (from checkOutputsAreNotRead()), to be reported as main()
// reports those of parseViewerOptions(), exit 2.
bool isUsageError(const Error& error);

// "WIDTHxHEIGHT", each side 1..kMaxImageDimension, within the pixel cap.
WindowSize parseWindowSize(std::string_view text);

}  // namespace sg::viewer
