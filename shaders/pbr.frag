#version 330 core
// pbr.frag: glTF 2.0 metallic-roughness shading (the specification's Appendix B BRDF) under a
// directional key light, further lights (lights.frag) and a uniform sky, in linear RGB.
// docs/rendering.md explains the model and the light units. The output is linear; the sRGB
// framebuffer encodes it once when it is stored (and decodes it for blending).

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec4 vWorldTangent;
in vec2 vTexcoord0;
in vec2 vTexcoord1;
in vec4 vColor;

// Material (sg/scene/material.hpp). Textures a material lacks are bound to a 1x1 white one,
// which leaves the factors alone; only the normal map needs a flag.
uniform vec4 uBaseColorFactor;
uniform float uMetallicFactor;
uniform float uRoughnessFactor;
uniform vec3 uEmissiveFactor;
uniform float uNormalScale;
uniform float uOcclusionStrength;
uniform int uAlphaMode;  // 0 opaque, 1 mask, 2 blend
uniform float uAlphaCutoff;
uniform bool uUnlit;
uniform bool uHasNormalTexture;
uniform bool uHasTangents;
// -1 when the item's world matrix times its skin mirrors (a negative determinant), else 1: the
// bitangent is rebuilt as cross(normal, tangent), and under a mirror M that cross product of the
// transformed normal and tangent is -M applied to the mesh's own bitangent.
uniform float uMirrorSign;
uniform sampler2D uBaseColorTexture;  // sRGB, decoded by the GL
uniform sampler2D uMetallicRoughnessTexture;
uniform sampler2D uNormalTexture;
uniform sampler2D uOcclusionTexture;
uniform sampler2D uEmissiveTexture;  // sRGB
// Per texture slot, in the order above: which TEXCOORD_n it reads and its KHR_texture_transform.
uniform int uTexCoordSet[5];
uniform mat3 uUvTransform[5];

// The frame's lights: shaders/lights.frag, linked into this program.
uniform vec3 uKeyToLight;
uniform vec3 uKeyRadiance;
int lightCount();
bool lightAt(int i, vec3 position, out vec3 toLight, out vec3 radiance);

uniform vec3 uAmbient;                      // sky radiance, linear RGB
uniform vec3 uCameraPosition;               // world space
uniform bool uOrthographic;
uniform vec3 uToCamera;  // orthographic: the unit direction toward the camera, everywhere

layout(location = 0) out vec4 fragColor;

const float kPi = 3.14159265358979;

// v / |v|, scaled by its largest component first: toward a camera 5e20 away |v|^2 overflows
// float (5e-20 away: underflows), and normalize() gives 0 or NaN. (blinn_phong.frag has the
// same.)
vec3 unitDirection(vec3 v) {
    float largest = max(max(abs(v.x), abs(v.y)), abs(v.z));
    return largest > 0.0 ? normalize(v / largest) : v;
}

vec2 uvFor(int slot) {
    vec2 uv = uTexCoordSet[slot] == 1 ? vTexcoord1 : vTexcoord0;
    return (uUvTransform[slot] * vec3(uv, 1.0)).xy;
}

// Appendix B: F Schlick, D Trowbridge-Reitz (GGX), V the height-correlated Smith term.
vec3 brdf(vec3 n, vec3 v, vec3 l, vec3 diffuseColor, vec3 f0, float alpha) {
    vec3 h = normalize(l + v);
    float nl = clamp(dot(n, l), 0.0, 1.0);
    float nv = clamp(dot(n, v), 1e-4, 1.0);
    float nh = clamp(dot(n, h), 0.0, 1.0);
    float vh = clamp(dot(v, h), 0.0, 1.0);
    vec3 fresnel = f0 + (vec3(1.0) - f0) * pow(1.0 - vh, 5.0);
    float a2 = alpha * alpha;
    float d = nh * nh * (a2 - 1.0) + 1.0;
    float distribution = a2 / (kPi * d * d);
    float ggxV = nl * sqrt(nv * nv * (1.0 - a2) + a2);
    float ggxL = nv * sqrt(nl * nl * (1.0 - a2) + a2);
    float visibility = ggxV + ggxL > 0.0 ? 0.5 / (ggxV + ggxL) : 0.0;
    vec3 diffuse = (vec3(1.0) - fresnel) * diffuseColor / kPi;
    return (diffuse + fresnel * distribution * visibility) * nl;
}

// The split-sum environment BRDF for a uniform sky, Karis's analytic fit (2014).
vec3 ambientSpecular(vec3 f0, float roughness, float nv) {
    const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
    const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
    vec4 r = roughness * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * nv)) * r.x + r.y;
    vec2 ab = vec2(-1.04, 1.04) * a004 + r.zw;
    return f0 * ab.x + ab.y;
}

vec3 shadingNormal(vec3 geometric) {
    if (!uHasNormalTexture) return geometric;
    vec3 t;
    float handedness = 1.0;
    if (uHasTangents) {
        t = vWorldTangent.xyz;
        handedness = vWorldTangent.w < 0.0 ? -1.0 : 1.0;
    } else {
        // No TANGENT: the direction of increasing u on screen, from derivatives (as the Khronos
        // sample viewer does), which assumes UVs unmirrored in the mesh's own space; a mirroring
        // world or skin matrix is uMirrorSign's to undo, as for TANGENT.
        vec2 uv = uvFor(2);
        vec2 uvDx = dFdx(uv), uvDy = dFdy(uv);
        vec3 pDx = dFdx(vWorldPosition), pDy = dFdy(vWorldPosition);
        float det = uvDx.x * uvDy.y - uvDy.x * uvDx.y;
        t = det != 0.0 ? (uvDy.y * pDx - uvDx.y * pDy) / det : vec3(0.0);
    }
    // unitDirection(), not normalize(): the tangent is as long as the item's scale, and of one
    // scaled by 1e20 (or 1e-20) the square overflows (underflows) float.
    t = unitDirection(t - geometric * dot(geometric, t));
    if (t == vec3(0.0)) return geometric;  // degenerate UVs: no frame to map into
    // On the back of a double-sided sheet the whole frame turns over (t, b and n, as the Khronos
    // sample viewer does), so the shading normal is the front's negated. `geometric` is already
    // turned, so b is taken before t turns: cross(-n, t) is the front's b negated, where
    // cross(-n, -t) would leave it as it was and tilt the back the wrong way along b.
    vec3 b = cross(geometric, t) * handedness * uMirrorSign;
    if (!gl_FrontFacing) t = -t;
    vec3 m = texture(uNormalTexture, uvFor(2)).rgb * 2.0 - 1.0;
    m.xy *= uNormalScale;
    return normalize(mat3(t, b, geometric) * m);
}

void main() {
    vec4 base = uBaseColorFactor * texture(uBaseColorTexture, uvFor(0)) * vColor;
    float alpha = base.a;
    if (uAlphaMode == 1) {
        if (alpha < uAlphaCutoff) discard;
        alpha = 1.0;
    } else if (uAlphaMode == 0) {
        alpha = 1.0;
    }

    // Outside these lengths length()'s square leaves float (a face stretched 1e20 along its
    // normal has one 1e-20 long, which read as no normal): unitDirection() then.
    float len = length(vWorldNormal);
    vec3 geometric = len > 1e-18 && len < 1e18 ? vWorldNormal / len : unitDirection(vWorldNormal);
    // Unlit materials, and points and lines without normals (zero vectors), show their colour.
    if (uUnlit || geometric == vec3(0.0)) {
        fragColor = vec4(base.rgb, alpha);
        return;
    }
    // Double-sided items show their back faces: shade those as the other side of a thin sheet.
    if (!gl_FrontFacing) geometric = -geometric;
    vec3 n = shadingNormal(geometric);
    vec3 v = uOrthographic ? uToCamera : unitDirection(uCameraPosition - vWorldPosition);

    vec4 mr = texture(uMetallicRoughnessTexture, uvFor(1));
    float metallic = clamp(uMetallicFactor * mr.b, 0.0, 1.0);
    float roughness = clamp(uRoughnessFactor * mr.g, 0.0, 1.0);
    // A perfectly smooth surface has an infinitely sharp highlight that no pixel samples.
    float alphaRoughness = max(roughness * roughness, 1e-3);
    vec3 diffuseColor = mix(base.rgb, vec3(0.0), metallic);
    vec3 f0 = mix(vec3(0.04), base.rgb, metallic);

    vec3 color = vec3(0.0);
    // A black key light is skipped, as it was when it sat in the list.
    if (uKeyRadiance != vec3(0.0)) {
        color += uKeyRadiance * brdf(n, v, uKeyToLight, diffuseColor, f0, alphaRoughness);
    }
#ifndef SG_KEY_LIGHT_ONLY
    // Compiled out of the program for frames with no further lights, as in blinn_phong.frag
    // (mesh_pass.cpp builds both): the loop costs even with no light to visit (performance.md).
    for (int i = 0; i < lightCount(); ++i) {
        vec3 l, radiance;
        if (!lightAt(i, vWorldPosition, l, radiance)) continue;
        color += radiance * brdf(n, v, l, diffuseColor, f0, alphaRoughness);
    }
#endif

    // Occlusion darkens indirect light only, as glTF says.
    float occlusion = 1.0 + uOcclusionStrength * (texture(uOcclusionTexture, uvFor(3)).r - 1.0);
    float nv = clamp(dot(n, v), 1e-4, 1.0);
    color += occlusion * uAmbient * (diffuseColor + ambientSpecular(f0, roughness, nv));
    color += uEmissiveFactor * texture(uEmissiveTexture, uvFor(4)).rgb;
    fragColor = vec4(color, alpha);
}
