#include "render/queue_throttle.hpp"

#include <algorithm>
#include <cstdint>

#include "sg/core/error.hpp"

namespace sg::render {

bool isSoftwareRasterizer(std::string_view glRenderer) {
    for (std::string_view name : {"llvmpipe", "softpipe", "Software Rasterizer"}) {
        if (glRenderer.find(name) != std::string_view::npos)
            return true;
    }
    return false;
}

QueueThrottle::~QueueThrottle() {
    release();
}

std::size_t QueueThrottle::instancesToDraw(long long trianglesEach, std::size_t wanted) const {
    if (chunk_ <= 0 || trianglesEach <= 0)
        return wanted;
    const long long room = std::max(chunk_ - queued_, 1LL);
    const auto fill = static_cast<unsigned long long>((room + trianglesEach - 1) / trianglesEach);
    return std::size_t(std::min<unsigned long long>(fill, wanted));
}

void QueueThrottle::drew(long long triangles) {
    queued_ += triangles;
    if (chunk_ <= 0 || queued_ < chunk_)
        return;
    queued_ = 0;
    if (fences_[0] != nullptr) {
        // As long as the driver takes, as glFinish would wait, in tries of a second; a failure
        // (a lost context) ends the wait with an error.
        constexpr std::uint64_t kNanoseconds = 1'000'000'000;
        GLenum result = GL_TIMEOUT_EXPIRED;
        while (result == GL_TIMEOUT_EXPIRED)
            result = gl_.ClientWaitSync(fences_[0], GL_SYNC_FLUSH_COMMANDS_BIT, kNanoseconds);
        gl_.DeleteSync(fences_[0]);
        fences_[0] = nullptr;
        if (result == GL_WAIT_FAILED) {
            throw Error(ErrorCode::Unsupported,
                        "Renderer::render(): glClientWaitSync failed while waiting for the driver");
        }
        ++waits_;
    }
    fences_[0] = fences_[1];
    fences_[1] = gl_.FenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    gl_.Flush();  // start the chunk now, not when the queue next fills
}

void QueueThrottle::beginFrame() {
    release();
    queued_ = 0;
    waits_ = 0;
}

void QueueThrottle::release() {
    for (GLsync& fence : fences_) {
        if (fence != nullptr)
            gl_.DeleteSync(fence);
        fence = nullptr;
    }
}

}  // namespace sg::render
