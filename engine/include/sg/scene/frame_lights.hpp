// sg/scene/frame_lights.hpp: how many lights a scene gives the renderer, and the most it draws.
//
// The renderer's shaders hold a fixed number of lights (256) and Renderer::render() refuses a frame
// with more rather than leave some out. That is found only when the scene is drawn; the loaders
// count the scene's lights here as they load it, so that `sg validate` and the viewer say so up
// front.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace sg {

class Scene;  // not included: sg/render/frame.hpp takes the constant from here

// The most lights one frame may have: the key light and kMaxFrameLights - 1 more, or, when the key
// light is black, kMaxFrameLights further lights (shaders/lights.frag's kMaxLights: 256 of them
// fill the 16 KiB uniform block OpenGL 3.3 guarantees; the renderer's limits,
// sg/render/frame.hpp's kMaxPunctualLights among them, derive from this one).
inline constexpr std::size_t kMaxFrameLights = 256;

// The lights flattenScene() gives a frame of `scene`, counted as render() counts them: every
// DirectionalLightComponent and PunctualLightComponent on a live node, but the key light (the
// first directional light in hierarchy order) not when it is black (colour or intensity 0),
// since it takes no slot then. (A scene without lights gets the one default light.)
std::size_t frameLightCount(Scene& scene);

// "the scene has N lights; the renderer draws at most 256, so it will not render" when
// frameLightCount() is over the limit, for a loader to put after its file and pointer; nothing
// otherwise.
std::optional<std::string> tooManyLightsWarning(Scene& scene);

}  // namespace sg
