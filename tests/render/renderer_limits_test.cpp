// The renderer at the driver's limits: a size past GL_MAX_RENDERBUFFER_SIZE, and buffers the
// driver could not allocate. Both are simulated through the GL function table (a driver that
// reports a small limit, or leaves a renderbuffer without storage, as Mesa does when it is out
// of memory), so that nothing large is allocated.
#include <gtest/gtest.h>

#include <string_view>

#include "sg/platform/osmesa/osmesa_context.hpp"
#include "sg/render/frame.hpp"
#include "sg/render/gl_functions.hpp"
#include "sg/render/renderer.hpp"
#include "support/expect_error.hpp"

namespace {

using sg::ErrorCode;
using sg::OsMesaContext;
using sg::test::throwsError;

// OSMesa's functions, but glGetIntegerv says GL_MAX_RENDERBUFFER_SIZE is 256.
void APIENTRY getIntegervWithSmallRenderbuffers(GLenum name, GLint* data) {
    reinterpret_cast<sg::gl::PFNGLGETINTEGERVPROC>(OsMesaContext::getProcAddress("glGetIntegerv"))(
        name, data);
    if (name == GL_MAX_RENDERBUFFER_SIZE)
        *data = 256;
}
void* smallRenderbuffers(const char* name) {
    if (std::string_view(name) == "glGetIntegerv")
        return reinterpret_cast<void*>(&getIntegervWithSmallRenderbuffers);
    return OsMesaContext::getProcAddress(name);
}

// A storage call that allocates nothing, as Mesa's when malloc fails: the renderbuffer stays 0x0
// and no GL error is raised.
void APIENTRY noMultisampleStorage(GLenum, GLsizei, GLenum, GLsizei, GLsizei) {}
void APIENTRY noStorage(GLenum, GLenum, GLsizei, GLsizei) {}
void* noMultisampleMemory(const char* name) {
    if (std::string_view(name) == "glRenderbufferStorageMultisample")
        return reinterpret_cast<void*>(&noMultisampleStorage);
    return OsMesaContext::getProcAddress(name);
}
void* noResolveMemory(const char* name) {
    if (std::string_view(name) == "glRenderbufferStorage")
        return reinterpret_cast<void*>(&noStorage);
    return OsMesaContext::getProcAddress(name);
}

// Storage for 256 pixels a side at most, as a driver with little memory left.
void APIENTRY smallMultisampleStorage(GLenum target, GLsizei samples, GLenum format, GLsizei width,
                                      GLsizei height) {
    if (width <= 256 && height <= 256) {
        reinterpret_cast<PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC>(OsMesaContext::getProcAddress(
            "glRenderbufferStorageMultisample"))(target, samples, format, width, height);
    }
}
void* littleMemory(const char* name) {
    if (std::string_view(name) == "glRenderbufferStorageMultisample")
        return reinterpret_cast<void*>(&smallMultisampleStorage);
    return OsMesaContext::getProcAddress(name);
}

// littleMemory, from a driver that queues an error for each buffer it could not allocate, as
// the GL spec lets a driver hold several error flags at once (Mesa holds one).
int queuedOutOfMemory = 0;
void APIENTRY queueingMultisampleStorage(GLenum target, GLsizei samples, GLenum format,
                                         GLsizei width, GLsizei height) {
    smallMultisampleStorage(target, samples, format, width, height);
    if (width > 256 || height > 256)
        ++queuedOutOfMemory;
}
GLenum APIENTRY getQueuedError() {
    if (queuedOutOfMemory > 0) {
        --queuedOutOfMemory;
        return GL_OUT_OF_MEMORY;
    }
    return reinterpret_cast<sg::gl::PFNGLGETERRORPROC>(
        OsMesaContext::getProcAddress("glGetError"))();
}
void* littleMemoryQueueingErrors(const char* name) {
    if (std::string_view(name) == "glRenderbufferStorageMultisample")
        return reinterpret_cast<void*>(&queueingMultisampleStorage);
    if (std::string_view(name) == "glGetError")
        return reinterpret_cast<void*>(&getQueuedError);
    return OsMesaContext::getProcAddress(name);
}

TEST(RendererLimits, ASizePastTheDriversLimitNamesTheLimit) {
    OsMesaContext context;
    EXPECT_EQ(sg::render::Renderer(&smallRenderbuffers, 64, 64).maxSize(), 256);
    EXPECT_TRUE(throwsError(
        [] { sg::render::Renderer r(&smallRenderbuffers, 512, 128); }, ErrorCode::InvalidArgument,
        "Renderer::resize(): size 512x128 exceeds this driver's limit of 256 per side "
        "(GL_MAX_RENDERBUFFER_SIZE 256, GL_MAX_VIEWPORT_DIMS 16384x16384)"));
}

// It read "the multisampled framebuffer (1024x512, 4 samples, GL_SRGB8_ALPHA8) is incomplete:
// GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT, GL_NO_ERROR", which says nothing of memory.
TEST(RendererLimits, BuffersThatCannotBeAllocatedSaySo) {
    OsMesaContext context;
    ASSERT_EQ(sg::render::Renderer(&OsMesaContext::getProcAddress, 1, 1).samples(), 4);
    EXPECT_TRUE(throwsError(
        [] { sg::render::Renderer r(&noMultisampleMemory, 1024, 512); }, ErrorCode::Unsupported,
        "OffscreenTarget::OffscreenTarget(): out of memory: the 4-sample colour buffer of the "
        "1024x512 target (about 8 MiB, of 18 MiB for its three buffers) could not be allocated"));
    EXPECT_TRUE(throwsError(
        [] { sg::render::Renderer r(&noResolveMemory, 1024, 512); }, ErrorCode::Unsupported,
        "OffscreenTarget::OffscreenTarget(): out of memory: the resolved colour buffer of the "
        "1024x512 target (about 2 MiB, of 18 MiB for its three buffers) could not be allocated"));
}

// It freed the old target and kept none: width() then read through a null pointer, and the
// viewer, resized past the memory it has, lost its picture for good.
TEST(RendererLimits, AResizeThatCannotBeAllocatedKeepsTheOldSize) {
    OsMesaContext context;
    sg::render::Renderer renderer(&littleMemory, 64, 32);
    EXPECT_TRUE(throwsError(
        [&] { renderer.resize(1024, 512); }, ErrorCode::Unsupported,
        "OffscreenTarget::OffscreenTarget(): out of memory: the 4-sample colour buffer of the "
        "1024x512 target (about 8 MiB, of 18 MiB for its three buffers) could not be allocated"));
    EXPECT_EQ(renderer.width(), 64);
    EXPECT_EQ(renderer.height(), 32);
    sg::render::Frame frame;
    frame.clearColor = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
    const sg::Image image = renderer.renderToImage(frame);
    ASSERT_EQ(image.width, 64);
    ASSERT_EQ(image.height, 32);
    EXPECT_EQ(image.pixels[0], 255);  // the red background, drawn at the old size
    EXPECT_EQ(image.pixels[1], 0);
}

// The errors left queued by the failed allocation were taken for the old size's own: the
// renderer was left without a target, though resize() keeps the old size.
TEST(RendererLimits, ErrorsQueuedByAFailedResizeDoNotLoseTheOldSize) {
    OsMesaContext context;
    sg::render::Renderer renderer(&littleMemoryQueueingErrors, 64, 32);
    EXPECT_TRUE(throwsError([&] { renderer.resize(1024, 512); }, ErrorCode::Unsupported,
                            "OffscreenTarget::OffscreenTarget(): out of memory: the 4-sample "
                            "colour buffer of the 1024x512 target (about 8 MiB, of 18 MiB for "
                            "its three buffers) could not be allocated (GL_OUT_OF_MEMORY)"));
    EXPECT_EQ(renderer.width(), 64);
    EXPECT_EQ(renderer.height(), 32);
    EXPECT_EQ(renderer.renderToImage(sg::render::Frame{}).width, 64);
}

}  // namespace
