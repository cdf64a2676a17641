#include "render/light_uniforms.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "render/finite.hpp"
#include "render/unit_direction.hpp"
#include "sg/core/error.hpp"

namespace sg::render {

namespace {

[[noreturn]] void fail(ErrorCode code, const std::string& what) {
    throw Error(code, "Renderer::render(): " + what);
}

bool isBlack(const DirectionalLight& key) {
    return key.color * key.intensity == glm::vec3(0.0f);
}

}  // namespace

void checkLights(const DirectionalLight& key, std::span<const PunctualLight> lights) {
    // A black key light is no light: LightUniforms::set() gives its slot to the others.
    const std::size_t count = lights.size() + (isBlack(key) ? 0 : 1);
    if (count > std::size_t(kMaxShaderLights)) {
        fail(ErrorCode::Unsupported, "the frame has " + std::to_string(count) +
                                         " lights; the shaders take at most " +
                                         std::to_string(kMaxShaderLights));
    }
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const PunctualLight& light = lights[i];
        const std::string label = "light " + std::to_string(i);
        if (light.type != PunctualLight::Type::Directional &&
            light.type != PunctualLight::Type::Point && light.type != PunctualLight::Type::Spot) {
            fail(ErrorCode::InvalidArgument,
                 label + " has unknown type " + std::to_string(int(light.type)));
        }
        if (!isFinite(light.position) || !isFinite(light.direction) || !isFinite(light.color) ||
            !std::isfinite(light.intensity) || !std::isfinite(light.range) ||
            !std::isfinite(light.innerConeAngle) || !std::isfinite(light.outerConeAngle)) {
            fail(ErrorCode::NonFinite, "a value of " + label + " is NaN or infinite");
        }
        if (light.type != PunctualLight::Type::Point && light.direction == glm::vec3(0.0f)) {
            fail(ErrorCode::ZeroVector, "the direction of " + label + " is zero");
        }
    }
}

namespace {

// One element of lights.frag's uLights, as std140 lays it out: each vec3 on a 16-byte boundary
// with the scalar after it in its last 4 bytes, the vec2 on an 8-byte one, the struct rounded up
// to 16.
struct LightRecord {
    glm::vec3 position;
    float range;
    glm::vec3 direction;
    GLint type;
    glm::vec3 radiance;
    float padding0;
    glm::vec2 cone;
    float padding1[2];
};
static_assert(sizeof(LightRecord) == 64 && offsetof(LightRecord, direction) == 16 &&
              offsetof(LightRecord, type) == 28 && offsetof(LightRecord, radiance) == 32 &&
              offsetof(LightRecord, cone) == 48);
// The whole block: GL 3.3's guaranteed GL_MAX_UNIFORM_BLOCK_SIZE, filled exactly.
constexpr GLsizeiptr kBlockBytes = GLsizeiptr(sizeof(LightRecord)) * kMaxShaderLights;
static_assert(kBlockBytes == 16384);

LightRecord recordOf(const PunctualLight& light) {
    LightRecord r{};
    r.type = GLint(light.type);
    r.position = light.position;
    r.direction = light.type == PunctualLight::Type::Point ? glm::vec3(0.0f, 0.0f, -1.0f)
                                                           : normalizedAnyLength(light.direction);
    r.radiance = light.color * light.intensity;
    r.range = std::max(light.range, 0.0f);
    // KHR_lights_punctual's smooth cone: t = clamp(cos * scale + offset, 0, 1), squared.
    const float cosOuter = std::cos(light.outerConeAngle);
    const float cosInner = std::cos(light.innerConeAngle);
    const float scale = 1.0f / std::max(1e-3f, cosInner - cosOuter);
    r.cone = glm::vec2(scale, -cosOuter * scale);
    return r;
}

}  // namespace

LightUniforms::LightUniforms(const gl::Functions& gl, const ShaderProgram& program, Lights lights)
    : gl_(gl),
      keyToLight_(program.uniform("uKeyToLight")),
      keyRadiance_(program.uniform("uKeyRadiance")),
      hasList_(lights == Lights::All) {
    if (!hasList_)
        return;
    count_ = program.uniform("uLightCount");
    const GLuint block = gl_.GetUniformBlockIndex(program.id(), "Lights");
    if (block == GL_INVALID_INDEX) {
        throw Error(ErrorCode::NotFound,
                    "LightUniforms::LightUniforms(): the program has no active uniform block "
                    "'Lights'");
    }
    // lights.frag's kMaxLights and LightRecord must agree with kMaxShaderLights and this layout.
    GLint bytes = 0;
    gl_.GetActiveUniformBlockiv(program.id(), block, GL_UNIFORM_BLOCK_DATA_SIZE, &bytes);
    if (bytes != kBlockBytes) {
        throw Error(ErrorCode::Unsupported,
                    "LightUniforms::LightUniforms(): the uniform block 'Lights' is " +
                        std::to_string(bytes) + " bytes, and light_uniforms.cpp lays out " +
                        std::to_string(kBlockBytes));
    }
    gl_.UniformBlockBinding(program.id(), block, kLightsBinding);
    gl_.GenBuffers(1, &buffer_);
    gl_.BindBuffer(GL_UNIFORM_BUFFER, buffer_);
    gl_.BufferData(GL_UNIFORM_BUFFER, kBlockBytes, nullptr, GL_STREAM_DRAW);
    gl_.BindBuffer(GL_UNIFORM_BUFFER, 0);
}

LightUniforms::~LightUniforms() {
    if (buffer_ != 0)
        gl_.DeleteBuffers(1, &buffer_);
}

void LightUniforms::set(const DirectionalLight& key, std::span<const PunctualLight> lights) const {
    if (!hasList_ && !lights.empty()) {
        throw Error(ErrorCode::InvalidArgument,
                    "LightUniforms::set(): the program was built for the key light only, and "
                    "the frame has " +
                        std::to_string(lights.size()) + " further lights");
    }
    // The key light has uniforms of its own (black when the frame has none); the list holds
    // the others, up to kMaxShaderLights - 1 beside a key light, kMaxShaderLights without one.
    const glm::vec3 keyToLight = -normalizedAnyLength(key.direction);
    const glm::vec3 keyRadiance = key.color * key.intensity;
    gl_.Uniform3fv(keyToLight_, 1, glm::value_ptr(keyToLight));
    gl_.Uniform3fv(keyRadiance_, 1, glm::value_ptr(keyRadiance));
    if (!hasList_)
        return;
    const std::size_t room = std::size_t(kMaxShaderLights) - (isBlack(key) ? 0 : 1);
    const std::span<const PunctualLight> drawn = lights.first(std::min(lights.size(), room));
    std::array<LightRecord, kMaxShaderLights> records;
    std::transform(drawn.begin(), drawn.end(), records.begin(), recordOf);
    gl_.Uniform1i(count_, GLint(drawn.size()));
    // Orphaning the store (BufferData) gives this frame fresh memory rather than wait for the
    // last frame's draws; only the lights the shader reads are written.
    gl_.BindBuffer(GL_UNIFORM_BUFFER, buffer_);
    gl_.BufferData(GL_UNIFORM_BUFFER, kBlockBytes, nullptr, GL_STREAM_DRAW);
    if (!drawn.empty()) {
        gl_.BufferSubData(GL_UNIFORM_BUFFER, 0, GLsizeiptr(drawn.size() * sizeof(LightRecord)),
                          records.data());
    }
    gl_.BindBuffer(GL_UNIFORM_BUFFER, 0);
    gl_.BindBufferBase(GL_UNIFORM_BUFFER, kLightsBinding, buffer_);
}

}  // namespace sg::render
