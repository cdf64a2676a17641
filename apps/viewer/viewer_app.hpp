// apps/viewer/viewer_app.hpp: sgview's main loop: window, renderer, UI and session together.
//
// Each frame: events in (window or input script), the clock advances the scene, the scene is
// flattened for the camera in use at the size of the view's rectangle (panel_layout.hpp), the
// panels are built, the renderer draws the frame offscreen and it is blitted into that
// rectangle (view_target.hpp), the UI is drawn over it, and the buffers swap. Scripted runs do
// the same with a fixed step and a hidden window, then write the screenshot and the dump.
#pragma once

#include "asset_locator.hpp"
#include "viewer_options.hpp"

namespace sg::viewer {

// The process exit status: 0 done, 1 failed (the message is on stderr), 2 a usage error found
// once the scene has loaded (checkOutputsAreNotRead()); the others are main()'s.
int runViewer(const ViewerOptions& options, const AssetSearch& search);

}  // namespace sg::viewer
