// render/light_uniforms.hpp (private): the frame's lights as shaders/lights.frag reads them.
//
// Both programs (blinn_phong.frag for built-in shapes, pbr.frag for glTF items) link lights.frag
// and are given the same lights, so that every light lights every item: the key light
// (Frame::light) in uniforms of its own, which the shaders light inline as the one-light shader
// did, and Frame::lights in a list they loop over, held in a uniform block (compiled out of the
// Blinn-Phong program the renderer uses for frames without further lights:
// LightUniforms::Lights::KeyOnly).
#pragma once

#include <span>

#include "render/shader_program.hpp"
#include "sg/render/frame.hpp"

namespace sg::render {

// The most lights the shaders take: the key light and kMaxPunctualLights more, or, when the key
// light is black (a scene of point and spot lights only), that many further lights. The loaders
// warn of a scene with more (sg::tooManyLightsWarning()), from the same constant.
inline constexpr int kMaxShaderLights = int(kMaxFrameLights);  // lights.frag's kMaxLights

// The uniform buffer binding point of lights.frag's block, the same in every program.
inline constexpr GLuint kLightsBinding = 0;

// Renderer::render()'s checks of Frame::lights: at most kMaxShaderLights lights, the key light
// counted unless black (Unsupported past them: a light the shaders cannot take would leave the
// picture darker than the frame says), known types, finite values, nonzero directions where
// they count.
void checkLights(const DirectionalLight& key, std::span<const PunctualLight> lights);

class LightUniforms {
  public:
    // What the program reads: All, or KeyOnly for one whose shader compiled the loop over the
    // list out (it has none of the list's uniforms).
    enum class Lights { All, KeyOnly };
    // The locations in a program that links lights.frag (NotFound where one is missing), and,
    // for All, the program's block bound to kLightsBinding and a buffer of its own for it.
    LightUniforms(const gl::Functions& gl, const ShaderProgram& program,
                  Lights lights = Lights::All);
    ~LightUniforms();
    LightUniforms(const LightUniforms&) = delete;
    LightUniforms& operator=(const LightUniforms&) = delete;
    // Sets them for the program in use, from lights checkLights() accepted, and binds the
    // buffer to kLightsBinding. A KeyOnly program takes no further lights (InvalidArgument).
    void set(const DirectionalLight& key, std::span<const PunctualLight> lights) const;

  private:
    const gl::Functions& gl_;
    GLint keyToLight_, keyRadiance_;
    bool hasList_;      // without the list, count_ is -1 and there is no buffer
    GLint count_ = -1;  // uLightCount
    GLuint buffer_ = 0;
};

}  // namespace sg::render
