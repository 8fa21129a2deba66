// Main pass: the thesis' per-fragment Phong model (digest eq. 2.0-2.4) plus emission, summed
// over every light of the scene, each attenuated, cone-limited and shadowed; writes linear HDR
// colour and the per-pixel velocity, or (DISPLAY_OUTPUT, a frame that neither blurs nor keeps
// its HDR image) the display value straight into the 8-bit target.
//
//   i = m_e + m_a a_scene + sum_i att spot (m_a l_a + shadow (m_d l_d max(N.L, 0)
//                                                             + m_s l_s max(R.V, 0)^s))
//
// As in OpenGL's fixed pipeline the specular term is zero where N.L <= 0 (a surface facing
// away from a light gets no highlight from it).
//
// Variant defines (render/passes/PhongVariant.h builds them from what a draw and a frame use,
// so a variant declares and reads only what it needs): BASE_COLOR_TEXTURE, EMISSIVE_TEXTURE,
// NORMAL_MAP (texture and tangents), METALLIC_ROUGHNESS_TEXTURE (per-texel m_d, m_s and s, as
// common/material_mapping.glsl), OCCLUSION_TEXTURE (the ambient term), SPECULAR_TEXTURE and
// SPECULAR_COLOR_TEXTURE (KHR_materials_specular: the dielectric F0), VERTEX_COLORS, ALPHA_MASK,
// ALPHA_BLEND, UNLIT, DOUBLE_SIDED, and the layered extensions CLEARCOAT (CLEARCOAT_NORMAL_MAP),
// SHEEN, TRANSMISSION and DIFFUSE_TRANSMISSION (common/material_layers.glsl) per material; POINTS_AND_LINES per primitive (unlit base
// colour, no surface features); DIRECTIONAL_LIGHTS, POINT_LIGHTS, SPOT_LIGHTS, SHADOW_MAPS_2D and
// SHADOW_CUBES, SHADOW_CASCADES (light 0's map is an atlas of cascades,
// common/shadow_cascades.glsl), SHUTTER_VELOCITY (velocities between the shutter's open and close matrices),
// SHADOW_FACTOR_OUTPUT (debug: lights 0..3's shadow factors), CLUSTERED_LIGHTS (the loop
// walks the fragment's cluster list, common/light_clusters.glsl) and DISPLAY_OUTPUT with
// TONE_MAPPING (common/display_encoding.glsl) per frame, and SPECULAR_TAIL (`--specular-lobes 2`:
// a second lobe k2 max(N.H, 0)^s2 fitted to GGX's tail, common/specular_tail.glsl) per frame. The light array is in shader order (render/core/LightTable.h):
// light i < SHADOW_MAPS_2D uses 2D map i, the next SHADOW_CUBES lights cube map i - SHADOW_MAPS_2D.
#include "common/bindings.glsl"
#include "common/lights.glsl"
#include "common/shadow.glsl"
#if SHADOW_CASCADES > 1
#include "common/shadow_cascades.glsl"
#define FIRST_SINGLE_MAP 1 // map 0 is the cascaded light's atlas
#else
#define FIRST_SINGLE_MAP 0
#endif
// Variants whose m_s varies per pixel: the base colour (a metal's F0) or the dielectric F0 does.
#if !defined(POINTS_AND_LINES) &&                                                              \
    (defined(METALLIC_ROUGHNESS_TEXTURE) || defined(BASE_COLOR_TEXTURE) ||                     \
     defined(VERTEX_COLORS) || defined(SPECULAR_TEXTURE) || defined(SPECULAR_COLOR_TEXTURE))
#define PER_PIXEL_SPECULAR
#endif
#if defined(PER_PIXEL_SPECULAR) || (defined(SPECULAR_TAIL) && !defined(POINTS_AND_LINES))
#include "common/material_mapping.glsl"
#endif
#ifdef SPECULAR_TAIL
#include "common/specular_tail.glsl"
#endif

#if defined(CLEARCOAT) || defined(SHEEN) || defined(TRANSMISSION) ||                        \
    defined(DIFFUSE_TRANSMISSION)
#define MATERIAL_LAYERS
#endif

in vec3 vPosition;
in vec3 vNormal;
in vec2 vTexcoord0;
in vec2 vTexcoord1;
in vec4 vClip;
in vec4 vPreviousClip;
#if SHADOW_MAPS_2D > 0
in vec4 vShadowClip[SHADOW_MAPS_2D]; // phong.vert: light i's map lookup position
#ifdef DOUBLE_SIDED
in vec4 vShadowOffset[SHADOW_MAPS_2D];
#endif
#endif
#if defined(NORMAL_MAP) || defined(CLEARCOAT_NORMAL_MAP)
in vec4 vTangent;
#endif
#ifdef VERTEX_COLORS
in vec4 vColor;
#endif

layout(location = OUTPUT_COLOR) out vec4 outColor;
const float kMaxHdr = 65504.0; // the largest 16-bit float
#ifdef DISPLAY_OUTPUT
#include "common/display_encoding.glsl"
#else
layout(location = OUTPUT_VELOCITY) out vec2 outVelocity;
#endif
#ifdef SHUTTER_VELOCITY
in vec4 vCloseClip; // the shutter's close time; vPreviousClip is its open time
#endif
#ifdef SHADOW_FACTOR_OUTPUT
// Debug output for the shadow references: lights 0..3's shadow factors (1 lit, 0 shadowed).
layout(location = OUTPUT_SHADOW_FACTORS) out vec4 outShadowFactors;
#endif

struct TextureSlot {
    int texcoord;   // 0 or 1
    mat3 transform; // KHR_texture_transform
};

uniform vec4 uMaterialAmbient;
uniform vec4 uMaterialDiffuse;
uniform vec4 uMaterialSpecular;
uniform vec4 uMaterialEmission;
uniform float uShininess;
#ifdef ALPHA_MASK
uniform float uAlphaCutoff;
#endif
#ifdef BASE_COLOR_TEXTURE
uniform TextureSlot uBaseColorSlot;
layout(binding = TEXTURE_BASE_COLOR) uniform sampler2D uBaseColorTexture;
#endif
#ifdef EMISSIVE_TEXTURE
uniform TextureSlot uEmissiveSlot;
layout(binding = TEXTURE_EMISSIVE) uniform sampler2D uEmissiveTexture;
#endif
#ifdef NORMAL_MAP
uniform TextureSlot uNormalSlot;
uniform float uNormalScale;
layout(binding = TEXTURE_NORMAL) uniform sampler2D uNormalTexture;
#endif

#ifdef PER_PIXEL_SPECULAR
uniform float uMetallicFactor;
uniform float uRoughnessFactor;
uniform vec3 uDielectricSpecular; // F0 of the dielectric part (ior, KHR_materials_specular)
#endif
#if defined(SPECULAR_TAIL) && !defined(PER_PIXEL_SPECULAR)
uniform float uRoughnessFactor; // the tail lobe's (k2, s2) follow roughness
#endif
#if defined(PER_PIXEL_SPECULAR) || defined(POINTS_AND_LINES)
uniform vec3 uBaseColorFactor;
#endif
#if defined(SPECULAR_TEXTURE) || defined(SPECULAR_COLOR_TEXTURE)
// KHR_materials_specular: dielectric F0 = min(F0(ior) colour, 1) weight (PhongMapping's
// dielectricSpecular()), colour and weight each a factor times a texture.
uniform float uIorF0;
uniform float uSpecularFactor;
uniform vec3 uSpecularColorFactor;
#endif
#ifdef SPECULAR_TEXTURE
uniform TextureSlot uSpecularSlot;
layout(binding = TEXTURE_SPECULAR) uniform sampler2D uSpecularTexture; // weight in A
#endif
#ifdef SPECULAR_COLOR_TEXTURE
uniform TextureSlot uSpecularColorSlot;
layout(binding = TEXTURE_SPECULAR_COLOR) uniform sampler2D uSpecularColorTexture; // sRGB
#endif
#ifdef METALLIC_ROUGHNESS_TEXTURE
uniform TextureSlot uMetallicRoughnessSlot;
uniform float uDiffuseWeight; // 1 - KHR_materials_transmission
layout(binding = TEXTURE_METALLIC_ROUGHNESS) uniform sampler2D uMetallicRoughnessTexture;
#endif
#ifdef OCCLUSION_TEXTURE
uniform TextureSlot uOcclusionSlot;
uniform float uOcclusionStrength;
layout(binding = TEXTURE_OCCLUSION) uniform sampler2D uOcclusionTexture;
#endif

uniform vec3 uSceneAmbient;
#ifdef LIGHT_COUNT
const int kLightCount = LIGHT_COUNT; // a constant loop bound: the JIT unrolls the light loop
#else
uniform int uLightCount;
#define kLightCount uLightCount
#endif
#ifdef CLUSTERED_LIGHTS
#include "common/light_clusters.glsl"
#endif
#ifdef SPOT_LIGHTS
uniform bool uLinearSpotRamp;
#endif

vec2 slotTexcoord(TextureSlot slot) {
    vec2 uv = slot.texcoord == 1 ? vTexcoord1 : vTexcoord0;
    return (slot.transform * vec3(uv, 1.0)).xy;
}
#ifdef MATERIAL_LAYERS
#include "common/material_layers.glsl"
#endif

// What the colour output gets: the HDR colour, or its display value. RGBA16F holds at most
// 65504: clamp instead of overflowing to infinity (which motion blur and tone mapping would
// spread as NaN); the display value is clamped the same so both paths give one image.
vec4 finalColor(vec3 color, float alpha) {
    vec4 hdr = vec4(min(color, vec3(kMaxHdr)), alpha);
#ifdef DISPLAY_OUTPUT
    return displayEncoded(hdr);
#else
    return hdr;
#endif
}

// The direction L towards `light` and its distance and cone attenuation at vPosition; false
// when the light adds nothing there.
bool incidence(Light light, out vec3 L, out float attenuation) {
    attenuation = 1.0;
#if defined(POINT_LIGHTS) || defined(SPOT_LIGHTS)
#ifdef DIRECTIONAL_LIGHTS
    bool directional = light.position.w == 0.0;
#else
    bool directional = false;
#endif
    if (directional) {
        L = light.position.xyz;
    } else {
        vec3 toLight = light.position.xyz - vPosition;
        float d = length(toLight);
        L = toLight / max(d, 1e-20);
        attenuation = distanceAttenuation(light, d);
    }
#ifdef SPOT_LIGHTS
    if (int(light.cone.w) == LIGHT_SPOT)
        attenuation *= spotFactor(light, dot(-L, light.spotDirection.xyz), uLinearSpotRamp);
#endif
#else
    L = light.position.xyz;
#endif
    return attenuation > 0.0;
}

// One light's term of the sum, given its shadow factor.
#ifdef SPECULAR_TAIL
vec3 lightTerm(Light light, vec3 L, float attenuation, float shadow, vec3 N, vec3 V, vec3 ma,
               vec3 md, vec3 ms, float shininess, vec3 msTail, float tailShininess) {
#else
vec3 lightTerm(Light light, vec3 L, float attenuation, float shadow, vec3 N, vec3 V, vec3 ma,
               vec3 md, vec3 ms, float shininess) {
#endif
    float NdotL = dot(N, L);
    vec3 diffuse = md * light.diffuse.rgb * max(NdotL, 0.0); // eq. 2.1
    vec3 specular = vec3(0.0);
    if (NdotL > 0.0) {
        vec3 R = reflect(-L, N);
        // pow(0, 0) is undefined in GLSL; GL's fixed pipeline defines the limit 1.
        float RdotV = max(dot(R, V), 0.0);
        float lobe = shininess > 0.0 ? pow(RdotV, shininess) : 1.0;
        specular = ms * light.specular.rgb * lobe; // 2.2
#ifdef SPECULAR_TAIL
        // The second lobe, on the half vector: GGX's tail past the first lobe's fall-off.
        float NdotH = max(dot(N, normalize(L + V)), 0.0);
        specular += msTail * light.specular.rgb * pow(NdotH, tailShininess);
#endif
    }
    return attenuation * (ma * light.ambient.rgb + shadow * (diffuse + specular));
}

// Light i's shadow factor: 2D maps were read up front (mapShadow), cube maps are read here;
// lights past the first SHADOW_MAPS_2D + SHADOW_CUBES cast none.
float shadowOf(int i, vec3 normal, float mapShadow[SHADOW_MAPS_2D + 1]) {
#if SHADOW_MAPS_2D > 0
    if (i < SHADOW_MAPS_2D)
        return mapShadow[i];
#endif
#if SHADOW_CUBES > 0
    if (i >= SHADOW_MAPS_2D && i < SHADOW_MAPS_2D + SHADOW_CUBES)
        return shadowFromCube(lights[i], vPosition, normal);
#endif
    return 1.0;
}

void main() {
#ifdef VERTEX_COLORS
    vec4 base = vColor;
#else
    vec4 base = vec4(1.0);
#endif
#ifdef BASE_COLOR_TEXTURE
    base *= texture(uBaseColorTexture, slotTexcoord(uBaseColorSlot));
#endif
    float alpha = uMaterialDiffuse.a * base.a;
#ifdef ALPHA_MASK
    if (alpha < uAlphaCutoff)
        discard;
#endif
#ifndef ALPHA_BLEND
    alpha = 1.0;
#endif

    // Velocity in texture units, digest eq. 3.3: (H - H_prev) / 2 with both in NDC.
#if defined(SHUTTER_VELOCITY) && !defined(DISPLAY_OUTPUT)
    outVelocity = (vCloseClip.xy / vCloseClip.w - vPreviousClip.xy / vPreviousClip.w) * 0.5;
#elif !defined(DISPLAY_OUTPUT)
    outVelocity = (vClip.xy / vClip.w - vPreviousClip.xy / vPreviousClip.w) * 0.5;
#endif
#ifdef SHADOW_FACTOR_OUTPUT
    outShadowFactors = vec4(1.0);
#endif

#if defined(POINTS_AND_LINES)
    // Points and lines: unlit, as three.js's PointsMaterial and LineBasicMaterial draw glTF's:
    // the base colour factor times the texture and vertex colour.
    outColor = finalColor(uBaseColorFactor * base.rgb, alpha);
#elif defined(UNLIT)
    // KHR_materials_unlit: PhongMapping puts the base colour factor in m_e; the texture and
    // vertex colour multiply it as they would the diffuse colour.
    outColor = finalColor(uMaterialEmission.rgb * base.rgb, alpha);
#else
    vec3 emission = uMaterialEmission.rgb;
#ifdef EMISSIVE_TEXTURE
    emission *= texture(uEmissiveTexture, slotTexcoord(uEmissiveSlot)).rgb;
#endif

    // Zero-length or NaN normals in the data: the triangle's own normal (facing the viewer).
    vec3 interpolated = vNormal;
    if (!(dot(interpolated, interpolated) > 1e-30) || any(isinf(interpolated)))
        interpolated = cross(dFdx(vPosition), dFdy(vPosition));
    vec3 geometricNormal = normalize(interpolated);
#ifdef DOUBLE_SIDED
    if (!gl_FrontFacing)
        geometricNormal = -geometricNormal;
#endif
    // Light i < SHADOW_MAPS_2D's factor from its 2D map: a loop of constant count, unrolled, so
    // each map is a fixed sampler and a fixed varying.
    float mapShadow[SHADOW_MAPS_2D + 1]; // + 1: GLSL has no empty arrays
#if SHADOW_CASCADES > 1
    mapShadow[0] = cascadedShadow(vPosition, vShadowClip[0].xyz, geometricNormal);
#endif
#if SHADOW_MAPS_2D > 0
    for (int i = FIRST_SINGLE_MAP; i < SHADOW_MAPS_2D; ++i) {
#ifdef DOUBLE_SIDED
        vec4 clip = gl_FrontFacing ? vShadowClip[i] : vShadowClip[i] - 2.0 * vShadowOffset[i];
#else
        vec4 clip = vShadowClip[i];
#endif
        mapShadow[i] = shadowFromClip(i, clip);
    }
#endif
#if defined(SHADOW_FACTOR_OUTPUT) && (SHADOW_MAPS_2D > 0 || SHADOW_CUBES > 0)
    // Every light's factor, also where N.L <= 0 (the comparison leaves those pixels out).
    for (int i = 0; i < min(kLightCount, 4); ++i)
        outShadowFactors[i] = shadowOf(i, geometricNormal, mapShadow);
#endif
    vec3 N = geometricNormal;
#ifdef NORMAL_MAP
    // A zero or NaN tangent (or one along the normal) cannot carry a normal map.
    vec3 tangent = vTangent.xyz - N * dot(N, vTangent.xyz);
    if (vTangent.w != 0.0 && dot(tangent, tangent) > 1e-20) {
        vec3 T = normalize(tangent);
        vec3 B = cross(N, T) * sign(vTangent.w);
        vec3 n = texture(uNormalTexture, slotTexcoord(uNormalSlot)).xyz * 2.0 - 1.0;
        n.xy *= uNormalScale;
        N = normalize(mat3(T, B, geometricNormal) * n);
    }
#endif
    vec3 V = normalize(-vPosition); // the camera sits at the origin of camera-relative space

    vec3 ma = uMaterialAmbient.rgb * base.rgb;  // m_a (= m_d, GL_AMBIENT_AND_DIFFUSE: textured too)
    vec3 md = uMaterialDiffuse.rgb * base.rgb;  // m_d
    vec3 ms = uMaterialSpecular.rgb;            // m_s
    float shininess = uShininess;               // s
#ifdef PER_PIXEL_SPECULAR
    vec3 dielectricF0 = uDielectricSpecular;
#endif
#if defined(SPECULAR_TEXTURE) || defined(SPECULAR_COLOR_TEXTURE)
    vec3 specularColor = uSpecularColorFactor;
    float specularWeight = uSpecularFactor;
#ifdef SPECULAR_COLOR_TEXTURE
    specularColor *= texture(uSpecularColorTexture, slotTexcoord(uSpecularColorSlot)).rgb;
#endif
#ifdef SPECULAR_TEXTURE
    specularWeight *= texture(uSpecularTexture, slotTexcoord(uSpecularSlot)).a;
#endif
    dielectricF0 = min(vec3(uIorF0) * specularColor, vec3(1.0)) * clamp(specularWeight, 0.0, 1.0);
#endif
#ifdef METALLIC_ROUGHNESS_TEXTURE
    // glTF: metallic in B, roughness in G, each times its factor.
    vec4 metallicRoughness =
        texture(uMetallicRoughnessTexture, slotTexcoord(uMetallicRoughnessSlot));
    float metallic = clamp(uMetallicFactor * metallicRoughness.b, 0.0, 1.0);
    float roughness = uRoughnessFactor * metallicRoughness.g;
    shininess = shininessFromRoughness(roughness);
    vec3 baseColor = uBaseColorFactor * base.rgb;
    md = baseColor * ((1.0 - metallic) * uDiffuseWeight);
    ma = md; // GL_AMBIENT_AND_DIFFUSE, as PhongMapping sets the factors
    ms = specularReflectance(mix(dielectricF0, baseColor, metallic), roughness) *
         specularLobeScale(shininess);
#elif defined(SPECULAR_TEXTURE) || defined(SPECULAR_COLOR_TEXTURE)
    ms = specularReflectance(mix(dielectricF0, uBaseColorFactor * base.rgb,
                                 clamp(uMetallicFactor, 0.0, 1.0)),
                             uRoughnessFactor) *
         specularLobeScale(shininess);
#elif defined(BASE_COLOR_TEXTURE) || defined(VERTEX_COLORS)
    // m_s = F0 (E_ss + F0 (1 - E_ss)) (s + 2) / 2 with this pixel's F0 = mix(dielectric, c,
    // metallic): textures and vertex colours tint a metal's highlights. A dielectric keeps the
    // per-material m_s bit for bit.
    if (uMetallicFactor > 0.0)
        ms = specularReflectance(mix(uDielectricSpecular, uBaseColorFactor * base.rgb,
                                     clamp(uMetallicFactor, 0.0, 1.0)),
                                 uRoughnessFactor) *
             specularLobeScale(shininess);
#endif
#ifdef SPECULAR_TAIL
    // m_s carries specularLobeScale(s) k1 on top of the reflectance; the tail lobe's k2 replaces
    // it: msTail = reflectance k2.
#ifdef METALLIC_ROUGHNESS_TEXTURE
    vec2 tail = specularTail(roughness);
#else
    vec2 tail = specularTail(uRoughnessFactor);
#endif
    vec3 msTail = ms * (tail.x / specularLobeScale(shininess));
    float tailShininess = tail.y;
#endif
#ifdef MATERIAL_LAYERS
    // The coat's normal map has its own tangent frame, from the interpolated tangent.
    mat3 tangentFrame = mat3(vec3(0.0), vec3(0.0), geometricNormal);
    bool hasFrame = false;
#ifdef CLEARCOAT_NORMAL_MAP
    vec3 coatTangent = vTangent.xyz - geometricNormal * dot(geometricNormal, vTangent.xyz);
    if (vTangent.w != 0.0 && dot(coatTangent, coatTangent) > 1e-20) {
        vec3 T = normalize(coatTangent);
        tangentFrame = mat3(T, cross(geometricNormal, T) * sign(vTangent.w), geometricNormal);
        hasFrame = true;
    }
#endif
    Layers layers = prepareLayers(N, V, tangentFrame, hasFrame, ma, md);
    vec3 layered = vec3(0.0);
#endif
#ifdef OCCLUSION_TEXTURE
    // glTF: occlusion (R) darkens indirect light only, blended in by its strength.
    float occlusion = texture(uOcclusionTexture, slotTexcoord(uOcclusionSlot)).r;
    vec3 color = emission + ma * uSceneAmbient * (1.0 + uOcclusionStrength * (occlusion - 1.0));
#else
    vec3 color = emission + ma * uSceneAmbient; // m_e + m_a a_scene (eq. 2.0, counted once)
#endif

    vec3 L;
    float attenuation;
#ifdef CLUSTERED_LIGHTS
    LightCursor cursor = clusterLights();
    for (int i = nextLight(cursor); i >= 0; i = nextLight(cursor)) {
        if (!mayReach(i))
            continue; // listed, but out of range here
#else
    for (int i = 0; i < kLightCount; ++i) {
#endif
        Light light = lights[i];
        if (!incidence(light, L, attenuation))
            continue;
        float shadow = shadowOf(i, geometricNormal, mapShadow);
#ifdef SPECULAR_TAIL
        color += lightTerm(light, L, attenuation, shadow, N, V, ma, md, ms, shininess, msTail,
                           tailShininess);
#else
        color += lightTerm(light, L, attenuation, shadow, N, V, ma, md, ms, shininess);
#endif
#ifdef MATERIAL_LAYERS
        layered += layerLightTerm(layers, light, L, attenuation * shadow, N, V);
#endif
    }
#ifdef MATERIAL_LAYERS
    color = layeredColor(layers, color, layered, uSceneAmbient);
#endif
#ifdef TRANSMISSION
    // Premultiplied (ForwardPhongPass blends these with ONE, ONE_MINUS_SRC_ALPHA): the
    // reflected light over the share of the background that comes through.
#ifdef METALLIC_ROUGHNESS_TEXTURE
    float share = transmittedShare(metallic, uLayerBaseColor * base.rgb);
#else
    float share = transmittedShare(uLayerMetallic, uLayerBaseColor * base.rgb);
#endif
    vec4 reflected = finalColor(color, alpha);
    outColor = vec4(reflected.rgb * alpha, alpha * (1.0 - share));
#else
    outColor = finalColor(color, alpha);
#endif
#endif
}
