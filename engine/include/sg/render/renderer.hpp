// sg/render/renderer.hpp: draws Frames with OpenGL 3.3 core into an offscreen image.
//
// The renderer works with whatever context is current (OSMesa headless, a GLFW window) and
// takes every GL function from it through the given get-proc-address callback. It owns its GPU
// resources: the built-in meshes, one Blinn-Phong program and a 4x multisampled sRGB target,
// resolved to single-sample for readback. Lighting runs in linear RGB; values are encoded to
// sRGB once, when stored, so a linear 0.5 reads back as 188. glTF items (Frame::meshItems) are
// shaded with glTF's metallic-roughness model, their meshes and textures cached on the GPU for
// as long as the assets live (docs/rendering.md).
//
// Pitfalls:
//  - Construct, use and destroy a Renderer with its context current, on the thread that made it
//    current; destroy it before the context.
//  - render() resets the GL state it depends on, so other GL users of the context (a UI layer)
//    may change state between frames, but bindings it leaves are not restored.
//  - The glTF caches hold GL objects: a Renderer that outlives its assets frees their copies at
//    the next render(), not at once.
#pragma once

#include <memory>
#include <string>

#include "sg/io/image.hpp"
#include "sg/render/frame.hpp"
#include "sg/render/proc_address.hpp"

namespace sg::render {

class Renderer {
  public:
    static constexpr int kSamples = 4;  // fewer when the driver offers fewer

    // Loads GL functions, compiles the shaders, uploads the meshes and makes a width x height
    // target. Throws Unsupported for a missing context, a context older than 3.3 or a missing
    // function, and for a target the driver cannot allocate (naming the buffer and its size);
    // ParseError (with the log) when a shader does not compile; InvalidArgument for a size
    // outside 1..kMaxImageDimension per side, the pixel cap or the driver's limits (named:
    // GL_MAX_RENDERBUFFER_SIZE, GL_MAX_VIEWPORT_DIMS).
    Renderer(gl::ProcAddressFn getProcAddress, int width, int height);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Reallocates the target; the previous frame's pixels are lost. Same size checks as above.
    // If the new target cannot be allocated (Unsupported, out of memory), the renderer keeps a
    // target of its old size and throws.
    void resize(int width, int height);
    int width() const;
    int height() const;
    int samples() const;  // the sample count actually used
    // The largest side the driver draws, which resize() checks: the smaller of
    // GL_MAX_RENDERBUFFER_SIZE and GL_MAX_VIEWPORT_DIMS.
    int maxSize() const;

    // Draws the frame into the target, replacing what was there. Throws, before drawing
    // anything, NonFinite for NaN or infinite matrices, colours or light values (naming the
    // item), ZeroVector for a zero light direction, Unsupported for more than 9 lights (the
    // key light counted unless black), InvalidArgument for a singular view, and
    // for glTF items InvalidArgument for a null mesh, a primitive out of range, inconsistent mesh
    // data, joint indices past the joints given or a bad image; throws Unsupported if OpenGL
    // reports an error, and ParseError if the PBR program (compiled on the first frame with glTF
    // items) does not compile.
    void render(const Frame& frame);

    // The last rendered frame as RGBA8, sRGB-encoded, top row first.
    Image readPixels();

    // render() then readPixels().
    Image renderToImage(const Frame& frame);

    // Copies the last rendered frame into `framebuffer` (0: the window's default one), filling
    // 0, 0 .. width, height of it (or x, y .. x + width, y + height, in GL's window coordinates,
    // origin bottom left), scaled (linearly) if that is not the target's size. The bytes are
    // copied as stored, sRGB-encoded, which is what a window that is not sRGB-capable shows
    // correctly. Leaves framebuffer 0 bound for drawing and reading. InvalidArgument for a size
    // below 1 or a negative corner; Unsupported if OpenGL reports an error.
    void blitTo(unsigned framebuffer, int width, int height) {
        blitTo(framebuffer, 0, 0, width, height);
    }
    void blitTo(unsigned framebuffer, int x, int y, int width, int height);

    // Software rasterizers (Mesa's llvmpipe and softpipe, which OSMesa runs) keep every triangle
    // queued in a frame until they rasterize it: 100,000 built-in spheres held 1.1 to 2.2 GB.
    // So with one of those, render() sets a fence after every `triangles` it submits (splitting
    // instanced batches to do so; points and lines count one each) and waits for the fence two
    // chunks back, which keeps about three chunks queued. The default is
    // kSoftwareDrawChunkTriangles there (that scene then took 256 MB, in no more time) and 0, no
    // waiting, on hardware drivers, where a wait in mid-frame would only stall the CPU.
    // InvalidArgument for a negative count.
    static constexpr long long kSoftwareDrawChunkTriangles = 131072;
    void setDrawChunkTriangles(long long triangles);
    long long drawChunkTriangles() const;

    // What the last render() drew, for a viewer's statistics: its draw calls (one per instanced
    // batch, see instance_batches.hpp, more where draw chunks split one; one per glTF item),
    // the triangles of all of them and how often it waited for the driver (draw chunks above).
    struct Stats {
        int drawCalls = 0;
        long long triangles = 0;
        int queueWaits = 0;
    };
    const Stats& lastStats() const;

    // What the context says it is, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)" and "4.5 (Core
    // Profile) Mesa 22.3.6": golden images depend on both, so tests print them.
    const std::string& glRenderer() const;
    const std::string& glVersion() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sg::render
