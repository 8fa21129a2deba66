// The per-texel form of scenegraph/PhongMapping.cpp's toPhongMaterial, for variants that sample
// a metallicRoughness texture: the same constants and formulas, so a texture of one value gives
// the pixels of the same value as factors (tests/gl/MaterialTexturesGLTest.cpp checks it: "a
// uniform metallicRoughness texture gives the factors' pixels").

#ifndef MATERIAL_MAPPING_GLSL // phong.frag and common/material_layers.glsl both include it
#define MATERIAL_MAPPING_GLSL
const float kMinShininess = 0.0;
const float kMaxShininess = 8192.0;

// PhongMapping's shininessFromRoughness(): s = (2 / alpha^2 - 2) / 4 with alpha = r^2.
float shininessFromRoughness(float roughness) {
    float r = clamp(roughness, 0.0, 1.0);
    float alpha = r * r;
    float alpha2 = alpha * alpha;
    if (alpha2 < 2.0 / (4.0 * kMaxShininess + 2.0))
        return kMaxShininess;
    return clamp((2.0 / alpha2 - 2.0) / 4.0, kMinShininess, kMaxShininess);
}

// PhongMapping's singleScatteringEnergy(): E_ss at normal view, tabulated, linear between.
float singleScatteringEnergy(float roughness) {
    const float kEnergy[11] = float[11](1.0000, 0.9999, 0.9983, 0.9907, 0.9678, 0.9157, 0.8242, 0.6976, 0.5552, 0.4197, 0.3072);
    float r = clamp(roughness, 0.0, 1.0) * 10.0;
    int i = min(int(r), 9);
    return kEnergy[i] + (kEnergy[i + 1] - kEnergy[i]) * (r - float(i));
}

// PhongMapping's specularReflectance(): F0 (E_ss + F0 (1 - E_ss)).
vec3 specularReflectance(vec3 f0, float roughness) {
    float energy = singleScatteringEnergy(roughness);
    return f0 * (energy + f0 * (1.0 - energy));
}

// PhongMapping's specularLobeScale(): the factor m_s carries on top of F0.
float specularLobeScale(float shininess) {
    return shininess < 1.0 ? shininess + 0.5 : (shininess + 2.0) / 2.0;
}
#endif
