// The light array of the main pass (std430, mirrors render/GpuLight.h) and the thesis' Phong
// terms, digest equations 2.0-2.4, in camera-relative world space.

#include "common/constants.glsl"

struct Light {
    vec4 position;      // w = 0: unit direction towards the light; w = 1: position
    vec4 spotDirection; // xyz: unit direction the light shines
    vec4 ambient;       // l_a
    vec4 diffuse;       // l_d
    vec4 specular;      // l_s
    vec4 cone;          // x: cos inner, y: cos outer, z: range (0 = infinite), w: type
    vec4 attenuation;   // x: constant, y: linear, z: quadratic
    ivec4 shadow;       // x: shadow map slot or -1, y: 1 for a cube map
    vec4 shadowParams;  // x: constant bias, y: normal offset per unit distance (or constant),
                        // z: near, w: far (cube maps)
    mat4 shadowMatrix;  // camera-relative position -> light clip space (2D maps)
};

layout(std430, binding = BUFFER_LIGHTS) readonly buffer Lights {
    Light lights[];
};

// PhongMapping's distanceAttenuation(): 1 / (c + l d + q d^2) times the KHR_lights_punctual
// range window clamp(1 - (d / range)^4, 0, 1).
float distanceAttenuation(Light light, float d) {
    float denom = light.attenuation.x + light.attenuation.y * d +
                  light.attenuation.z * max(d * d, 1e-8);
    float falloff = 1.0 / max(denom, 1e-8);
    float range = light.cone.z;
    if (range > 0.0) {
        float r = d / range;
        falloff *= clamp(1.0 - r * r * r * r, 0.0, 1.0);
    }
    return falloff;
}

// PhongMapping's spotFactor(): t = clamp((cos a - cos outer) / max(1e-4, cos inner - cos outer),
// 0, 1); t^2 (KHR_lights_punctual's smooth falloff) or t (the source's linear ramp).
float spotFactor(Light light, float cosAngle, bool linearRamp) {
    float scale = 1.0 / max(1e-4, light.cone.x - light.cone.y);
    float t = clamp((cosAngle - light.cone.y) * scale, 0.0, 1.0);
    return linearRamp ? t : t * t;
}
