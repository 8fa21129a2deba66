// Main pass: the thesis' per-fragment Phong model (digest eq. 2.0-2.4) plus emission, summed
// over every light of the scene, each attenuated, cone-limited and shadowed; writes linear HDR
// colour and the per-pixel velocity.
//
//   i = m_e + m_a a_scene + sum_i att spot (m_a l_a + shadow (m_d l_d max(N.L, 0)
//                                                             + m_s l_s max(R.V, 0)^s))
//
// As in OpenGL's fixed pipeline the specular term is zero where N.L <= 0 (a surface facing
// away from a light gets no highlight from it).
#include "common/bindings.glsl"
#include "common/lights.glsl"
#include "common/shadow.glsl"

#ifndef SHUTTER_VELOCITY
#define SHUTTER_VELOCITY 0
#endif
#ifndef SHADOW_FACTOR_OUTPUT
#define SHADOW_FACTOR_OUTPUT 0
#endif

in vec3 vPosition;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vTexcoord0;
in vec2 vTexcoord1;
in vec4 vColor;
in vec4 vClip;
in vec4 vPreviousClip;

layout(location = OUTPUT_COLOR) out vec4 outColor;
layout(location = OUTPUT_VELOCITY) out vec2 outVelocity;
#if SHUTTER_VELOCITY
in vec4 vCloseClip; // the shutter's close time; vPreviousClip is its open time
#endif
#if SHADOW_FACTOR_OUTPUT
// Debug output for the shadow references: lights 0..3's shadow factors (1 lit, 0 shadowed).
layout(location = OUTPUT_SHADOW_FACTORS) out vec4 outShadowFactors;
#endif

struct TextureSlot {
    bool enabled;
    int texcoord; // 0 or 1
    mat3 transform; // KHR_texture_transform
};

uniform vec4 uMaterialAmbient;
uniform vec4 uMaterialDiffuse;
uniform vec4 uMaterialSpecular;
uniform vec4 uMaterialEmission;
uniform float uShininess;
uniform TextureSlot uBaseColorSlot;
uniform TextureSlot uEmissiveSlot;
uniform TextureSlot uNormalSlot;
uniform float uNormalScale;
uniform int uAlphaMode; // 0 opaque, 1 mask, 2 blend
uniform float uAlphaCutoff;
uniform bool uDoubleSided;
uniform bool uUnlit;

uniform vec3 uSceneAmbient;
uniform int uLightCount;
uniform bool uLinearSpotRamp;

layout(binding = TEXTURE_BASE_COLOR) uniform sampler2D uBaseColorTexture;
layout(binding = TEXTURE_EMISSIVE) uniform sampler2D uEmissiveTexture;
layout(binding = TEXTURE_NORMAL) uniform sampler2D uNormalTexture;

vec2 slotTexcoord(TextureSlot slot) {
    vec2 uv = slot.texcoord == 1 ? vTexcoord1 : vTexcoord0;
    return (slot.transform * vec3(uv, 1.0)).xy;
}

void main() {
    vec4 base = vColor;
    if (uBaseColorSlot.enabled)
        base *= texture(uBaseColorTexture, slotTexcoord(uBaseColorSlot));
    float alpha = uMaterialDiffuse.a * base.a;
    if (uAlphaMode == 1 && alpha < uAlphaCutoff)
        discard;

    vec3 emission = uMaterialEmission.rgb;
    if (uEmissiveSlot.enabled)
        emission *= texture(uEmissiveTexture, slotTexcoord(uEmissiveSlot)).rgb;

    // Velocity in texture units, digest eq. 3.3: (H - H_prev) / 2 with both in NDC.
#if SHUTTER_VELOCITY
    outVelocity = (vCloseClip.xy / vCloseClip.w - vPreviousClip.xy / vPreviousClip.w) * 0.5;
#else
    outVelocity = (vClip.xy / vClip.w - vPreviousClip.xy / vPreviousClip.w) * 0.5;
#endif
#if SHADOW_FACTOR_OUTPUT
    outShadowFactors = vec4(1.0);
#endif

    if (uUnlit) {
        // KHR_materials_unlit: PhongMapping puts the base colour factor in m_e; the texture and
        // vertex colour multiply it as they would the diffuse colour.
        outColor = vec4(uMaterialEmission.rgb * base.rgb, uAlphaMode == 2 ? alpha : 1.0);
        return;
    }

    vec3 geometricNormal = normalize(vNormal);
    if (uDoubleSided && !gl_FrontFacing)
        geometricNormal = -geometricNormal;
#if SHADOW_FACTOR_OUTPUT
    // Every light's factor, also where N.L <= 0 (the comparison leaves those pixels out).
    for (int i = 0; i < min(uLightCount, 4); ++i)
        outShadowFactors[i] = shadowFactor(lights[i], vPosition, geometricNormal);
#endif
    vec3 N = geometricNormal;
    if (uNormalSlot.enabled && vTangent.w != 0.0) {
        vec3 T = normalize(vTangent.xyz - N * dot(N, vTangent.xyz));
        vec3 B = cross(N, T) * sign(vTangent.w);
        vec3 n = texture(uNormalTexture, slotTexcoord(uNormalSlot)).xyz * 2.0 - 1.0;
        n.xy *= uNormalScale;
        N = normalize(mat3(T, B, (uDoubleSided && !gl_FrontFacing) ? -normalize(vNormal)
                                                                   : normalize(vNormal)) * n);
    }
    vec3 V = normalize(-vPosition); // the camera sits at the origin of camera-relative space

    vec3 ma = uMaterialAmbient.rgb * base.rgb;  // m_a (GL_AMBIENT_AND_DIFFUSE: textured too)
    vec3 md = uMaterialDiffuse.rgb * base.rgb;  // m_d
    vec3 ms = uMaterialSpecular.rgb;            // m_s
    vec3 color = emission + ma * uSceneAmbient; // m_e + m_a a_scene (eq. 2.0, counted once)

    for (int i = 0; i < uLightCount; ++i) {
        Light light = lights[i];
        vec3 L;
        float attenuation = 1.0;
        if (light.position.w == 0.0) {
            L = light.position.xyz;
        } else {
            vec3 toLight = light.position.xyz - vPosition;
            float d = length(toLight);
            L = toLight / max(d, 1e-20);
            attenuation = distanceAttenuation(light, d);
        }
        if (int(light.cone.w) == LIGHT_SPOT)
            attenuation *= spotFactor(light, dot(-L, light.spotDirection.xyz), uLinearSpotRamp);
        if (attenuation <= 0.0)
            continue;

        float NdotL = dot(N, L);
        vec3 diffuse = md * light.diffuse.rgb * max(NdotL, 0.0); // eq. 2.1
        vec3 specular = vec3(0.0);
        if (NdotL > 0.0) {
            vec3 R = reflect(-L, N);
            specular = ms * light.specular.rgb * pow(max(dot(R, V), 0.0), uShininess); // 2.2
        }
        float shadow = (NdotL > 0.0) ? shadowFactor(light, vPosition, geometricNormal) : 1.0;
        color += attenuation * (ma * light.ambient.rgb + shadow * (diffuse + specular));
    }
    outColor = vec4(color, uAlphaMode == 2 ? alpha : 1.0);
}
