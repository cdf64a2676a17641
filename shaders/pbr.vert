#version 330 core
// pbr.vert: a glTF primitive placed in the world, after morph targets and skinning, with what
// pbr.frag needs passed on in world space. One item per draw (uniforms, not instances).
// Attribute locations are render/gpu_primitive.hpp's; a missing attribute is disabled and its
// uHas... flag is false, so its (0, 0, 0, 1) default is never used as data.

layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec4 aTangent;  // xyz, w = bitangent sign
layout(location = 3) in vec2 aTexcoord0;
layout(location = 4) in vec2 aTexcoord1;
layout(location = 5) in vec4 aColor;    // linear RGBA
layout(location = 6) in uvec4 aJoints;
layout(location = 7) in vec4 aWeights;

uniform mat4 uViewProjection;
uniform mat4 uWorld;
uniform mat3 uNormalMatrix;  // inverse-transpose of uWorld's 3x3, from the CPU
uniform bool uHasColors;
uniform bool uSkinned;
// Per-item data for this frame, RGBA32F texels: uJointCount joint matrices (4 texels each,
// columns) from uItemBase, then the morph weights, 4 to a texel.
uniform samplerBuffer uItemData;
uniform int uItemBase;
uniform int uJointCount;
// Morph targets: texel (target * uVertexCount + vertex) * 3 + 0, 1, 2 holds the position,
// normal and tangent offsets (render/gpu_primitive.cpp).
uniform samplerBuffer uMorphDeltas;
uniform int uMorphTargets;
uniform int uVertexCount;

out vec3 vWorldPosition;
out vec3 vWorldNormal;
out vec4 vWorldTangent;
out vec2 vTexcoord0;
out vec2 vTexcoord1;
out vec4 vColor;

mat4 jointMatrix(uint joint) {
    // Clamped: a joint index past the skin may come with weight 0 (the CPU checks only the
    // weighted ones), and a fetch past the buffer is undefined in GL, a NaN times 0 included.
    int base = uItemBase + min(int(joint), uJointCount - 1) * 4;
    return mat4(texelFetch(uItemData, base), texelFetch(uItemData, base + 1),
                texelFetch(uItemData, base + 2), texelFetch(uItemData, base + 3));
}

float morphWeight(int target) {
    vec4 four = texelFetch(uItemData, uItemBase + uJointCount * 4 + target / 4);
    return four[target % 4];
}

void main() {
    vec3 position = aPosition;
    vec3 normal = aNormal;
    vec3 tangent = aTangent.xyz;
    for (int target = 0; target < uMorphTargets; ++target) {
        float weight = morphWeight(target);
        if (weight == 0.0) continue;
        int base = (target * uVertexCount + gl_VertexID) * 3;
        position += weight * texelFetch(uMorphDeltas, base).xyz;
        normal += weight * texelFetch(uMorphDeltas, base + 1).xyz;
        tangent += weight * texelFetch(uMorphDeltas, base + 2).xyz;
    }

    mat4 skin = mat4(1.0);
    if (uSkinned) {
        skin = aWeights.x * jointMatrix(aJoints.x) + aWeights.y * jointMatrix(aJoints.y) +
               aWeights.z * jointMatrix(aJoints.z) + aWeights.w * jointMatrix(aJoints.w);
    }
    vec4 world = uWorld * (skin * vec4(position, 1.0));
    vWorldPosition = world.xyz;
    // mat3(skin) stands in for its inverse-transpose: exact for joints that rotate, translate
    // and scale uniformly, which is what rigs do; a per-vertex inverse would cost too much.
    vWorldNormal = uNormalMatrix * (mat3(skin) * normal);
    vWorldTangent = vec4(mat3(uWorld) * (mat3(skin) * tangent), aTangent.w);
    vTexcoord0 = aTexcoord0;
    vTexcoord1 = aTexcoord1;
    vColor = uHasColors ? aColor : vec4(1.0);
    gl_Position = uViewProjection * world;
}
