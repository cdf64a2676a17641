// render/queue_throttle.hpp (private): bounds how much drawing a frame leaves queued in the driver.
//
// Mesa's software rasterizers (llvmpipe, softpipe: what OSMesa runs) set up and bin a frame's
// triangles ahead of the threads that rasterize them, and hold every queued triangle's binned
// data until it is drawn: 100,000 built-in spheres (96 M triangles) took 1.1 to 2.2 GB headless.
// glFlush does not bound that, waiting does. So after every chunk of triangles the throttle sets
// a fence and waits for the fence two chunks back: the driver keeps working on the last two
// chunks while the next is submitted, and holds about three chunks. A hardware driver has no
// such cost, and a wait in mid-frame would only stall the CPU there, so the renderer turns the
// throttle on for software rasterizers only (see Renderer::setDrawChunkTriangles).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "sg/render/gl_functions.hpp"

namespace sg::render {

// True for Mesa's CPU rasterizers, by their GL_RENDERER string: "llvmpipe (LLVM 15.0.6, 256
// bits)", "softpipe", and the classic "Software Rasterizer" (also under zink: "zink (llvmpipe
// ...)" is software too).
bool isSoftwareRasterizer(std::string_view glRenderer);

class QueueThrottle {
  public:
    explicit QueueThrottle(const gl::Functions& gl) : gl_(gl) {}
    ~QueueThrottle();
    QueueThrottle(const QueueThrottle&) = delete;
    QueueThrottle& operator=(const QueueThrottle&) = delete;

    // Triangles per chunk; 0 never waits. Takes effect from the next chunk.
    void setChunkTriangles(long long triangles) { chunk_ = triangles; }
    long long chunkTriangles() const { return chunk_; }

    // How many of `wanted` instances of `trianglesEach` triangles to draw before the next
    // drew(): all of them without a chunk, else enough to fill the chunk (at least one).
    std::size_t instancesToDraw(long long trianglesEach, std::size_t wanted) const;

    // Counts a draw of `triangles`; when the chunk is full, fences it and waits for the fence
    // two chunks back. Throws Unsupported if the wait fails.
    void drew(long long triangles);

    // Starts a frame: forgets the last one's fences (its readback waited for them anyway).
    void beginFrame();
    int waitsThisFrame() const { return waits_; }

  private:
    void release();

    const gl::Functions& gl_;
    long long chunk_ = 0;
    long long queued_ = 0;            // triangles drawn since the last fence
    std::array<GLsync, 2> fences_{};  // the last two chunks' fences, older first; null if none
    int waits_ = 0;
};

}  // namespace sg::render
