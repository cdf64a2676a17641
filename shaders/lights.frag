#version 330 core
// lights.frag: the frame's lights, for every shading model. It has no main(): the renderer links
// it into the programs of blinn_phong.frag and pbr.frag, so that built-in shapes and glTF items
// are lit by the same lights, with the same falloffs (render/light_uniforms.hpp fills them in).

// The key light (Frame::light), directional, apart from the list so that the shaders light a
// one-light scene with no loop at all: black when the frame has none.
uniform vec3 uKeyToLight;   // unit, from the surface toward the light
uniform vec3 uKeyRadiance;  // colour * intensity

// The further lights, in a uniform block (std140, so that light_uniforms.cpp can lay it out):
// 256 of 64 bytes fill the 16 KiB that OpenGL 3.3 guarantees a block (GL_MAX_UNIFORM_BLOCK_SIZE),
// where the default block's guaranteed 1024 fragment components would hold a few dozen. Only
// the first uLightCount are read. A black key light leaves its slot to them: kMaxShaderLights in
// all (light_uniforms.hpp).
const int kMaxLights = 256;
struct Light {
    vec3 position;   // world space; point and spot
    float range;     // 0: unlimited
    vec3 direction;  // unit, the way the light travels
    int type;        // 0 directional, 1 point, 2 spot
    vec3 radiance;   // colour * intensity
    vec2 cone;       // spot: scale and offset on cos(angle)
};
layout(std140) uniform Lights {
    Light uLights[kMaxLights];
};
uniform int uLightCount;

// The glTF specification's recommended falloffs (KHR_lights_punctual).
float rangeAttenuation(float distance, float range) {
    if (range <= 0.0) return 1.0 / (distance * distance);
    float ratio = distance / range;
    return clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0) / (distance * distance);
}

float spotAttenuation(vec3 toLight, int i) {
    float cd = dot(uLights[i].direction, -toLight);
    float t = clamp(cd * uLights[i].cone.x + uLights[i].cone.y, 0.0, 1.0);
    return t * t;
}

int lightCount() {
    return uLightCount;
}

// Light i as seen from `position`: `toLight` the unit vector toward it and `radiance` what
// reaches the point (colour * intensity, times the falloffs of a point or spot light). False
// for a point or spot light at the point itself, which has no direction.
bool lightAt(int i, vec3 position, out vec3 toLight, out vec3 radiance) {
    toLight = -uLights[i].direction;
    float attenuation = 1.0;
    if (uLights[i].type != 0) {
        vec3 offset = uLights[i].position - position;
        float distance = length(offset);
        if (distance <= 0.0) return false;
        toLight = offset / distance;
        attenuation = rangeAttenuation(distance, uLights[i].range);
        if (uLights[i].type == 2) attenuation *= spotAttenuation(toLight, i);
    }
    radiance = uLights[i].radiance * attenuation;
    return true;
}
