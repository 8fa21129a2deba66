// The layered glTF material extensions in the classic model (docs/materials.md, a section
// each), for phong.frag's variants that use them:
//   CLEARCOAT             KHR_materials_clearcoat: a second Phong lobe (its own exponent, from
//                         its roughness as PhongMapping maps the base's) on top, the base under
//                         it dimmed by 1 - c F_cc(N_cc.V); CLEARCOAT_NORMAL_MAP: its own normal.
//   SHEEN                 KHR_materials_sheen: Charlie's lobe per light, a rim (1 - N.V)^k,
//                         k = 1 / alpha, for its ambient and the base's albedo scaling.
//   TRANSMISSION          KHR_materials_transmission (+ _volume): the dielectric part lets
//                         t (1 - metallic) of what lies behind through (premultiplied blending),
//                         tinted by the base colour and Beer-Lambert over the thickness.
//   DIFFUSE_TRANSMISSION  KHR_materials_diffuse_transmission: a share of the diffuse term lit
//                         from behind (max(-N.L, 0)), in its colour.
// A texture slot whose texcoord is -1 is absent: the factor alone.
#include "common/material_mapping.glsl"

float layerSample(TextureSlot slot, sampler2D tex, int channel) {
    return slot.texcoord < 0 ? 1.0 : texture(tex, slotTexcoord(slot))[channel];
}
vec3 layerSampleRgb(TextureSlot slot, sampler2D tex) {
    return slot.texcoord < 0 ? vec3(1.0) : texture(tex, slotTexcoord(slot)).rgb;
}

#ifdef CLEARCOAT
uniform float uClearcoatFactor;
uniform float uClearcoatRoughness;
uniform TextureSlot uClearcoatSlot;
uniform TextureSlot uClearcoatRoughnessSlot;
layout(binding = TEXTURE_CLEARCOAT) uniform sampler2D uClearcoatTexture;                  // R
layout(binding = TEXTURE_CLEARCOAT_ROUGHNESS) uniform sampler2D uClearcoatRoughnessTexture; // G
#ifdef CLEARCOAT_NORMAL_MAP
uniform TextureSlot uClearcoatNormalSlot;
uniform float uClearcoatNormalScale;
layout(binding = TEXTURE_CLEARCOAT_NORMAL) uniform sampler2D uClearcoatNormalTexture;
#endif
const float kClearcoatF0 = 0.04; // the coat's ior 1.5: ((1.5 - 1) / (1.5 + 1))^2
#endif
#ifdef SHEEN
uniform vec3 uSheenColor;
uniform float uSheenRoughness;
uniform TextureSlot uSheenColorSlot;
uniform TextureSlot uSheenRoughnessSlot;
layout(binding = TEXTURE_SHEEN_COLOR) uniform sampler2D uSheenColorTexture;         // sRGB
layout(binding = TEXTURE_SHEEN_ROUGHNESS) uniform sampler2D uSheenRoughnessTexture; // A
#endif
#ifdef TRANSMISSION
uniform float uTransmissionFactor;
uniform float uLayerMetallic; // metallicFactor, for variants without the metallic texture
uniform vec3 uLayerBaseColor; // baseColorFactor (the texture and vertex colour multiply it)
uniform TextureSlot uTransmissionSlot;
layout(binding = TEXTURE_TRANSMISSION) uniform sampler2D uTransmissionTexture; // R
uniform float uThicknessFactor;
uniform TextureSlot uThicknessSlot;
layout(binding = TEXTURE_THICKNESS) uniform sampler2D uThicknessTexture; // G
// Beer-Lambert's per-unit-length transmittance: attenuationColor^(1 / attenuationDistance),
// (1, 1, 1) for an infinite distance (C++ side).
uniform vec3 uAttenuationPerUnit;
#endif
#ifdef DIFFUSE_TRANSMISSION
uniform float uDiffuseTransmissionFactor;
uniform vec3 uDiffuseTransmissionColor;
uniform TextureSlot uDiffuseTransmissionSlot;
layout(binding = TEXTURE_DIFFUSE_TRANSMISSION) uniform sampler2D uDiffuseTransmissionTexture; // A
#endif

// What a fragment's layers need in the light loop, set up once (prepareLayers()).
struct Layers {
    float baseWeight; // what reaches the base through the coat and the sheen
#ifdef CLEARCOAT
    vec3 coatNormal;
    float coatWeight;   // clearcoat factor times texture
    float coatShininess;
    float coatSpecular; // m_s of the coat's lobe
#endif
#ifdef SHEEN
    vec3 sheen;       // sheen colour times the rim at this view (the ambient's share)
    vec3 sheenColor;  // colour times texture
    float sheenAlpha; // roughness^2, at least 1 / 64
#endif
#ifdef DIFFUSE_TRANSMISSION
    vec3 backDiffuse; // m_d of light from behind
#endif
};

// The fresnel of a dielectric of F0 f0 at cosine c (Schlick).
float schlickFresnel(float f0, float c) {
    float m = 1.0 - clamp(c, 0.0, 1.0);
    float m2 = m * m;
    return f0 + (1.0 - f0) * m2 * m2 * m;
}

// Sets up the layers and takes the diffuse share that diffuse transmission moves behind from
// `md` and `ma`. `tangentFrame` is the base's (T, B, geometric normal), valid when hasFrame.
Layers prepareLayers(vec3 N, vec3 V, mat3 tangentFrame, bool hasFrame, inout vec3 ma,
                     inout vec3 md) {
    Layers layers;
    layers.baseWeight = 1.0;
#ifdef CLEARCOAT
    layers.coatNormal = tangentFrame[2];
#ifdef CLEARCOAT_NORMAL_MAP
    if (hasFrame) {
        vec3 n = texture(uClearcoatNormalTexture, slotTexcoord(uClearcoatNormalSlot)).xyz * 2.0 -
                 1.0;
        n.xy *= uClearcoatNormalScale;
        layers.coatNormal = normalize(tangentFrame * n);
    }
#endif
    layers.coatWeight =
        clamp(uClearcoatFactor * layerSample(uClearcoatSlot, uClearcoatTexture, 0), 0.0, 1.0);
    float coatRoughness = clamp(uClearcoatRoughness * layerSample(uClearcoatRoughnessSlot,
                                                                  uClearcoatRoughnessTexture, 1),
                                0.0, 1.0);
    layers.coatShininess = shininessFromRoughness(coatRoughness);
    layers.coatSpecular = specularReflectance(vec3(kClearcoatF0), coatRoughness).r *
                          specularLobeScale(layers.coatShininess);
    layers.baseWeight *=
        1.0 - layers.coatWeight * schlickFresnel(kClearcoatF0, dot(layers.coatNormal, V));
#endif
#ifdef SHEEN
    vec3 sheenColor = uSheenColor * layerSampleRgb(uSheenColorSlot, uSheenColorTexture);
    float sheenRoughness = clamp(
        uSheenRoughness * layerSample(uSheenRoughnessSlot, uSheenRoughnessTexture, 3), 0.0, 1.0);
    // Each light gets Charlie's lobe itself (layerLightTerm). The ambient and the albedo
    // scaling take a rim (1 - N.V)^k, k = 1 / alpha, for the lobe's directional albedo: Charlie's
    // D grows as sin(theta)^(1 / alpha) towards grazing (alpha = r^2, at least 1 / 64).
    float alpha = max(sheenRoughness * sheenRoughness, 1.0 / 64.0);
    float rim = pow(1.0 - clamp(dot(N, V), 0.0, 1.0), 1.0 / alpha);
    layers.sheenColor = sheenColor;
    layers.sheenAlpha = alpha;
    layers.sheen = sheenColor * rim;
    // The sheen's albedo scaling: the base gets what the fibres do not reflect.
    layers.baseWeight *= 1.0 - max(max(sheenColor.r, sheenColor.g), sheenColor.b) * rim;
#endif
#ifdef TRANSMISSION
    // With a transmission texture the C++ side uploads m_a and m_d without the factor's
    // 1 - t: the diffuse share is this texel's.
    if (uTransmissionSlot.texcoord >= 0) {
        float t = clamp(uTransmissionFactor * layerSample(uTransmissionSlot, uTransmissionTexture, 0),
                        0.0, 1.0);
        md *= 1.0 - t;
        ma *= 1.0 - t;
    }
#endif
#ifdef DIFFUSE_TRANSMISSION
    float share = clamp(uDiffuseTransmissionFactor *
                            layerSample(uDiffuseTransmissionSlot, uDiffuseTransmissionTexture, 3),
                        0.0, 1.0);
    layers.backDiffuse = md * share * uDiffuseTransmissionColor;
    md *= 1.0 - share;
    ma = ma * (1.0 - share) + layers.backDiffuse; // ambient light comes from both sides
#endif
    return layers;
}

// The layers' part of one light's term (attenuation and shadow in `lit`).
vec3 layerLightTerm(Layers layers, Light light, vec3 L, float lit, vec3 N, vec3 V) {
    vec3 term = vec3(0.0);
#ifdef CLEARCOAT
    float coatNdotL = dot(layers.coatNormal, L);
    if (coatNdotL > 0.0) {
        float RdotV = max(dot(reflect(-L, layers.coatNormal), V), 0.0);
        float lobe = layers.coatShininess > 0.0 ? pow(RdotV, layers.coatShininess) : 1.0;
        term += layers.coatWeight * layers.coatSpecular * lobe * light.specular.rgb;
    }
#endif
#ifdef SHEEN
    // glTF's own lobe: Charlie's D with Neubelt's visibility, times pi (l_d is radiance / pi).
    float NdotL = dot(N, L);
    float NdotV = clamp(dot(N, V), 1e-4, 1.0);
    if (NdotL > 0.0) {
        vec3 H = normalize(L + V);
        float NdotH = clamp(dot(N, H), 0.0, 1.0);
        float sinH = sqrt(max(1.0 - NdotH * NdotH, 0.0));
        float charlie = (2.0 + 1.0 / layers.sheenAlpha) * pow(sinH, 1.0 / layers.sheenAlpha) * 0.5;
        float visibility = 1.0 / (4.0 * (NdotL + NdotV - NdotL * NdotV));
        term += layers.sheenColor * charlie * visibility * NdotL * light.diffuse.rgb;
    }
#endif
#ifdef DIFFUSE_TRANSMISSION
    term += layers.backDiffuse * light.diffuse.rgb * max(-dot(N, L), 0.0);
#endif
    return lit * term;
}

// The layers over the base's colour: the base dimmed by what the coat and the sheen take, plus
// their own light (`layered`, the sum of layerLightTerm, and the sheen's ambient).
vec3 layeredColor(Layers layers, vec3 base, vec3 layered, vec3 sceneAmbient) {
#ifdef SHEEN
    layered += layers.sheen * sceneAmbient;
#endif
    return base * layers.baseWeight + layered;
}

#ifdef TRANSMISSION
// The share of what lies behind that comes through (premultiplied: the blend is
// src + dst (1 - alpha), so alpha = 1 - this): t (1 - metallic) of the light goes into the
// dielectric, tinted by the base colour and Beer-Lambert's attenuation over the thickness; the
// blend carries one factor for all three channels, so the tint's mean.
float transmittedShare(float metallic, vec3 baseColor) {
    float t = clamp(uTransmissionFactor * layerSample(uTransmissionSlot, uTransmissionTexture, 0),
                    0.0, 1.0);
    float thickness = uThicknessFactor * layerSample(uThicknessSlot, uThicknessTexture, 1);
    vec3 tint = baseColor * pow(uAttenuationPerUnit, vec3(thickness));
    return t * (1.0 - clamp(metallic, 0.0, 1.0)) * clamp(dot(tint, vec3(1.0 / 3.0)), 0.0, 1.0);
}
#endif
