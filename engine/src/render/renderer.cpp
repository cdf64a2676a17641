#include "sg/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#include "render/affine_inverse.hpp"
#include "render/camera_axis.hpp"
#include "render/finite.hpp"
#include "render/gpu_mesh.hpp"
#include "render/instance_batches.hpp"
#include "render/light_uniforms.hpp"
#include "render/mesh_pass.hpp"
#include "render/offscreen_target.hpp"
#include "render/queue_throttle.hpp"
#include "render/shader_program.hpp"
#include "render/shader_sources.hpp"
#include "sg/core/error.hpp"

namespace sg::render {

namespace {

[[noreturn]] void failNonFinite(const std::string& what) {
    throw Error(ErrorCode::NonFinite, "Renderer::render(): " + what + " is NaN or infinite");
}

// Everything render() checks before touching GL, so a bad frame leaves the target unchanged.
// Messages are built only on failure: this runs for every item of every frame.
void checkFrame(const Frame& frame) {
    if (!isFinite(frame.view))
        failNonFinite("the view matrix");
    if (!isFinite(frame.projection))
        failNonFinite("the projection matrix");
    if (!isFinite(frame.light.direction))
        failNonFinite("the light direction");
    if (!isFinite(frame.light.color) || !std::isfinite(frame.light.intensity))
        failNonFinite("the light colour or intensity");
    if (!isFinite(frame.ambient))
        failNonFinite("the ambient colour");
    if (!isFinite(frame.clearColor))
        failNonFinite("the clear colour");
    if (frame.light.direction == glm::vec3(0.0f)) {
        throw Error(ErrorCode::ZeroVector, "Renderer::render(): the light direction is zero");
    }
    checkLights(frame.light, frame.lights);
    for (std::size_t i = 0; i < frame.items.size(); ++i) {
        const DrawItem& item = frame.items[i];
        if (std::find(kBuiltinMeshes.begin(), kBuiltinMeshes.end(), item.mesh) ==
            kBuiltinMeshes.end()) {
            throw Error(ErrorCode::InvalidArgument,
                        "Renderer::render(): item " + std::to_string(i) +
                            " has unknown mesh kind " + std::to_string(int(item.mesh)));
        }
        const auto label = [&] {
            return "item " + std::to_string(i) + " (" + std::string(builtinMeshName(item.mesh)) +
                   ")";
        };
        if (!isFinite(item.world))
            failNonFinite("the world matrix of " + label());
        if (!isFinite(item.color))
            failNonFinite("the colour of " + label());
    }
}

struct Uniforms {
    GLint viewProjection;           // vertex stage
    GLint ambient, cameraPosition;  // fragment stage
    GLint orthographic, toCamera;   // fragment stage, for the highlight
};

// blinn_phong.frag (and lights.frag) linked, with its uniforms. Built twice from the same
// sources: with the loop over the further lights, and with it compiled out (SG_KEY_LIGHT_ONLY)
// for frames that have none, which the loop alone made 30% slower on llvmpipe.
struct BlinnPhong {
    std::unique_ptr<ShaderProgram> program;
    Uniforms uniforms{};
    std::unique_ptr<LightUniforms> lights;

    BlinnPhong(const gl::Functions& gl, LightUniforms::Lights which) {
        const std::string_view fragment = embeddedShader("blinn_phong.frag");
        program = std::make_unique<ShaderProgram>(
            gl, "blinn_phong.vert", embeddedShader("blinn_phong.vert"), "blinn_phong.frag",
            which == LightUniforms::Lights::All ? std::string(fragment)
                                                : withDefine(fragment, "SG_KEY_LIGHT_ONLY"),
            "lights.frag", embeddedShader("lights.frag"));
        const ShaderProgram& p = *program;
        uniforms = {.viewProjection = p.uniform("uViewProjection"),
                    .ambient = p.uniform("uAmbient"),
                    .cameraPosition = p.uniform("uCameraPosition"),
                    .orthographic = p.uniform("uOrthographic"),
                    .toCamera = p.uniform("uToCamera")};
        lights = std::make_unique<LightUniforms>(gl, p, which);
    }
};

}  // namespace

struct Renderer::Impl {
    // Declared first so that it is destroyed last: everything below holds a reference to it.
    std::unique_ptr<gl::Functions> gl;
    std::string renderer, version;
    int samples = 0;
    int maxSize = 0;     // the smaller of the renderbuffer and viewport limits
    std::string limits;  // where maxSize comes from, for the message
    std::unique_ptr<BlinnPhong> allLights, keyLightOnly;  // chosen per frame by its lights
    std::vector<std::unique_ptr<GpuMesh>> meshes;         // indexed by BuiltinMesh
    std::vector<long long> meshTriangles;                 // indexed by BuiltinMesh, for the stats
    Stats stats;
    std::unique_ptr<OffscreenTarget> target;
    // Per-item data, rebuilt and re-uploaded every frame (see instance_batches.hpp).
    InstanceBatches batches;
    GLuint instanceBuffer = 0;
    // glTF primitives (MeshDrawItems), with their cached GPU meshes and textures.
    std::unique_ptr<MeshPass> meshPass;
    QueueThrottle throttle;  // splits a frame's drawing into chunks on software rasterizers

    explicit Impl(gl::ProcAddressFn getProcAddress);
    ~Impl();

    OffscreenTarget& drawingTarget(const char* where) const {
        if (target == nullptr) {
            throw Error(ErrorCode::Unsupported,
                        std::string(where) +
                            ": the renderer has no target: a resize() failed "
                            "and its old size could not be allocated again");
        }
        return *target;
    }
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    void checkErrors(const char* where) const;
    // Empties the driver's error queue (a driver may hold several errors at once).
    void discardErrors() const;
    void checkSize(int width, int height, const char* where) const;
};

Renderer::Impl::Impl(gl::ProcAddressFn getProcAddress)
    : gl(std::make_unique<gl::Functions>(getProcAddress)), throttle(*gl) {
    const auto* versionText = reinterpret_cast<const char*>(gl->GetString(GL_VERSION));
    const auto* rendererText = reinterpret_cast<const char*>(gl->GetString(GL_RENDERER));
    if (versionText == nullptr || rendererText == nullptr) {
        throw Error(ErrorCode::Unsupported,
                    "Renderer::Renderer(): no OpenGL context is current on this thread");
    }
    version = versionText;
    renderer = rendererText;
    GLint major = 0, minor = 0;
    gl->GetIntegerv(GL_MAJOR_VERSION, &major);
    gl->GetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33) {
        throw Error(ErrorCode::Unsupported,
                    "Renderer::Renderer(): OpenGL 3.3 core is needed, "
                    "the current context is " +
                        version + " (" + renderer + ")");
    }
    GLint maxSamples = 0, maxRenderbuffer = 0, maxViewport[2] = {0, 0};
    gl->GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
    gl->GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
    gl->GetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
    samples = std::clamp(maxSamples, 0, kSamples);
    throttle.setChunkTriangles(isSoftwareRasterizer(renderer) ? kSoftwareDrawChunkTriangles : 0);
    maxSize = std::min({maxRenderbuffer, maxViewport[0], maxViewport[1]});
    limits = "GL_MAX_RENDERBUFFER_SIZE " + std::to_string(maxRenderbuffer) +
             ", GL_MAX_VIEWPORT_DIMS " + std::to_string(maxViewport[0]) + "x" +
             std::to_string(maxViewport[1]);

    allLights = std::make_unique<BlinnPhong>(*gl, LightUniforms::Lights::All);
    keyLightOnly = std::make_unique<BlinnPhong>(*gl, LightUniforms::Lights::KeyOnly);

    for (BuiltinMesh kind : kBuiltinMeshes) {
        const MeshData data = makeBuiltinMesh(kind);
        meshes.push_back(std::make_unique<GpuMesh>(*gl, data));
        meshTriangles.push_back(static_cast<long long>(data.indices.size() / 3));
    }
    gl->GenBuffers(1, &instanceBuffer);
    meshPass = std::make_unique<MeshPass>(*gl);  // compiles nothing until a frame needs it
    checkErrors("Renderer::Renderer()");
}

Renderer::Impl::~Impl() {
    gl->DeleteBuffers(1, &instanceBuffer);
}

void Renderer::Impl::checkErrors(const char* where) const {
    const GLenum error = gl->GetError();
    if (error != GL_NO_ERROR) {
        discardErrors();  // so that the next check reports only new errors
        throw Error(ErrorCode::Unsupported, std::string(where) + ": OpenGL reported " +
                                                gl::errorName(error) + " (" + renderer + ", " +
                                                version + ")");
    }
}

void Renderer::Impl::discardErrors() const {
    while (gl->GetError() != GL_NO_ERROR) {
    }
}

void Renderer::Impl::checkSize(int width, int height, const char* where) const {
    checkImageSize(width, height, where);
    if (width > maxSize || height > maxSize) {
        throw Error(ErrorCode::InvalidArgument,
                    std::string(where) + ": size " + std::to_string(width) + "x" +
                        std::to_string(height) + " exceeds this driver's limit of " +
                        std::to_string(maxSize) + " per side (" + limits + ")");
    }
}

Renderer::Renderer(gl::ProcAddressFn getProcAddress, int width, int height)
    : impl_(std::make_unique<Impl>(getProcAddress)) {
    resize(width, height);
}

Renderer::~Renderer() = default;

void Renderer::resize(int width, int height) {
    impl_->checkSize(width, height, "Renderer::resize()");
    Impl& impl = *impl_;
    const auto allocate = [&impl](int w, int h) {
        impl.target = std::make_unique<OffscreenTarget>(*impl.gl, w, h, impl.samples);
        impl.checkErrors("Renderer::resize()");
    };
    if (impl.target == nullptr) {  // the constructor's first size
        allocate(width, height);
        return;
    }
    const int oldWidth = impl.target->width(), oldHeight = impl.target->height();
    impl.target.reset();  // free the old target first: both at once may not fit
    try {
        allocate(width, height);
    } catch (const Error&) {
        // The old size fitted before, so the renderer goes on at it: a failed resize (out of
        // memory for a huge window) leaves a renderer that draws. Should even that fail, the
        // renderer is left without a target, which drawing then reports (drawingTarget()).
        // The failure may have left errors queued that the old size's own check would take for
        // its own: OffscreenTarget reads one, to say why.
        impl.discardErrors();
        try {
            allocate(oldWidth, oldHeight);
        } catch (const Error&) {
            impl.target.reset();
        }
        throw;
    }
}

int Renderer::width() const {
    return impl_->target ? impl_->target->width() : 0;
}
int Renderer::height() const {
    return impl_->target ? impl_->target->height() : 0;
}
int Renderer::maxSize() const {
    return impl_->maxSize;
}
int Renderer::samples() const {
    return impl_->samples;
}
const std::string& Renderer::glRenderer() const {
    return impl_->renderer;
}
const std::string& Renderer::glVersion() const {
    return impl_->version;
}

void Renderer::render(const Frame& frame) {
    checkFrame(frame);
    // The view of a camera under a rig of scale 1e13 has entries of 1e-13, which GLM's float
    // inverse alone turns into NaN (see affineInverse).
    glm::mat4 cameraWorld;
    switch (affineInverse(frame.view, cameraWorld)) {
        case InverseOutcome::Inverted:
            break;
        case InverseOutcome::Singular:
            throw Error(ErrorCode::InvalidArgument,
                        "Renderer::render(): the view matrix is singular");
        case InverseOutcome::OutOfRange:
            throw Error(ErrorCode::InvalidArgument,
                        "Renderer::render(): the view matrix's inverse is beyond float's range");
    }
    impl_->meshPass->prepare(frame);  // checks and uploads the glTF items, before any drawing
    const gl::Functions& gl = *impl_->gl;
    const BlinnPhong& blinnPhong = frame.lights.empty() ? *impl_->keyLightOnly : *impl_->allLights;
    const Uniforms& u = blinnPhong.uniforms;

    impl_->drawingTarget("Renderer::render()").bindForDrawing();
    // Everything the result depends on is set here, each frame, not assumed from defaults.
    gl.Enable(GL_FRAMEBUFFER_SRGB);
    gl.Enable(GL_MULTISAMPLE);
    gl.Enable(GL_DEPTH_TEST);
    gl.DepthFunc(GL_LEQUAL);
    gl.DepthMask(GL_TRUE);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.CullFace(GL_BACK);
    gl.PolygonMode(GL_FRONT_AND_BACK, frame.wireframe ? GL_LINE : GL_FILL);
    const glm::vec4& clear = frame.clearColor;
    gl.ClearColor(clear.r, clear.g, clear.b, clear.a);
    gl.ClearDepth(1.0);
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    gl.UseProgram(blinnPhong.program->id());
    const glm::mat4 viewProjection = frame.projection * frame.view;
    const glm::vec3 cameraPosition(cameraWorld[3]);
    gl.UniformMatrix4fv(u.viewProjection, 1, GL_FALSE, glm::value_ptr(viewProjection));
    gl.Uniform3fv(u.ambient, 1, glm::value_ptr(frame.ambient));
    blinnPhong.lights->set(frame.light, frame.lights);
    gl.Uniform3fv(u.cameraPosition, 1, glm::value_ptr(cameraPosition));
    gl.Uniform1i(u.orthographic, isOrthographic(frame.projection) ? 1 : 0);
    gl.Uniform3fv(u.toCamera, 1, glm::value_ptr(towardOrthographicCamera(cameraWorld)));

    InstanceBatches& batches = impl_->batches;
    batches.build(frame.items);
    if (!batches.instances().empty()) {
        // Orphaning the old store (BufferData rather than BufferSubData) lets the driver give
        // this frame fresh memory instead of waiting for the last frame's draws to finish.
        gl.BindBuffer(GL_ARRAY_BUFFER, impl_->instanceBuffer);
        gl.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(batches.instances().size_bytes()),
                      batches.instances().data(), GL_STREAM_DRAW);
        gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    }
    impl_->stats = {};
    QueueThrottle& throttle = impl_->throttle;
    throttle.beginFrame();
    const bool viewMirrored = isMirrored(frame.view);
    for (const InstanceBatch& batch : batches.batches()) {
        const long long trianglesEach = impl_->meshTriangles[std::size_t(batch.mesh)];
        impl_->stats.triangles += trianglesEach * static_cast<long long>(batch.count);
        if (batch.doubleSided) {
            gl.Disable(GL_CULL_FACE);
        } else {
            gl.Enable(GL_CULL_FACE);
        }
        // A mirror reverses the on-screen winding of the outside faces (see windsClockwise), so
        // the outside is what winds clockwise. gl_FrontFacing follows this setting too, which
        // keeps the double-sided normal flip right for mirrored items.
        gl.FrontFace(batch.mirrored != viewMirrored ? GL_CW : GL_CCW);
        const GpuMesh& mesh = *impl_->meshes[std::size_t(batch.mesh)];
        for (std::size_t done = 0; done < batch.count;) {
            const std::size_t count = throttle.instancesToDraw(trianglesEach, batch.count - done);
            mesh.drawInstances(impl_->instanceBuffer, batch.first + done, GLsizei(count));
            throttle.drew(trianglesEach * static_cast<long long>(count));
            impl_->stats.drawCalls += 1;
            done += count;
        }
    }
    const MeshPass::Counts meshCounts =
        impl_->meshPass->draw(frame, viewProjection, cameraWorld, throttle);
    impl_->stats.queueWaits = throttle.waitsThisFrame();
    impl_->stats.drawCalls += meshCounts.drawCalls;
    impl_->stats.triangles += meshCounts.triangles;
    gl.BindVertexArray(0);
    gl.UseProgram(0);
    gl.FrontFace(GL_CCW);
    gl.PolygonMode(GL_FRONT_AND_BACK, GL_FILL);  // other GL users of the context expect fill

    impl_->target->resolve();
    gl.Disable(GL_FRAMEBUFFER_SRGB);
    impl_->checkErrors("Renderer::render()");
}

Image Renderer::readPixels() {
    Image image = impl_->drawingTarget("Renderer::readPixels()").read();
    impl_->checkErrors("Renderer::readPixels()");
    return image;
}

Image Renderer::renderToImage(const Frame& frame) {
    render(frame);
    return readPixels();
}

void Renderer::blitTo(unsigned framebuffer, int x, int y, int width, int height) {
    if (width < 1 || height < 1) {
        throw Error(ErrorCode::InvalidArgument, "Renderer::blitTo(): size " +
                                                    std::to_string(width) + "x" +
                                                    std::to_string(height) + " is empty");
    }
    if (x < 0 || y < 0) {
        throw Error(ErrorCode::InvalidArgument, "Renderer::blitTo(): corner (" + std::to_string(x) +
                                                    ", " + std::to_string(y) + ") is negative");
    }
    impl_->drawingTarget("Renderer::blitTo()").blitTo(GLuint(framebuffer), x, y, width, height);
    impl_->checkErrors("Renderer::blitTo()");
}

void Renderer::setDrawChunkTriangles(long long triangles) {
    if (triangles < 0) {
        throw Error(ErrorCode::InvalidArgument, "Renderer::setDrawChunkTriangles(): " +
                                                    std::to_string(triangles) + " is negative");
    }
    impl_->throttle.setChunkTriangles(triangles);
}

long long Renderer::drawChunkTriangles() const {
    return impl_->throttle.chunkTriangles();
}

const Renderer::Stats& Renderer::lastStats() const {
    return impl_->stats;
}

}  // namespace sg::render
