#pragma once
// The bridge from glTF's physically based data to the classic OpenGL material and light state
// that the thesis' Phong shader (digest equations 2.0-2.4) consumes:
//
//     i_p = m_e + m_a * a_scene + sum_lights att * spot * (m_a * l_a + m_d * l_d * max(N.L, 0)
//                                                        + m_s * l_s * max(R.V, 0)^s)
//
// Pure functions of the scene data; the renderer packs the results into uniform blocks.

#include "Light.h"
#include "Material.h"

#include <glm/glm.hpp>

namespace penumbra {

struct PhongMaterial {
    glm::vec4 ambient{0.0f};  // m_a
    glm::vec4 diffuse{0.0f};  // m_d, alpha = base colour alpha
    glm::vec4 specular{0.0f}; // m_s
    glm::vec4 emission{0.0f}; // m_e
    float shininess = 1.0f;   // s
    // F0 of the material's dielectric part (dielectricSpecular()), for the shader's per-texel
    // form of this mapping when a metallicRoughness texture varies metallic and roughness.
    glm::vec3 dielectricSpecular{0.04f};
    // 1 - KHR_materials_transmission: the share of the dielectric part that reflects diffusely.
    float diffuseWeight = 1.0f;
    // The base colour factor, for the same per-texel form (m_a and m_d are not it for metals).
    glm::vec4 baseColor{1.0f};
};

enum class SpotFalloff {
    // KHR_lights_punctual's recommendation: t = clamp((cos a - cos outer) / (cos inner - cos
    // outer), 0, 1), intensity t^2 (smooth at both cone edges).
    Smooth,
    // The source's DirectX-style spot: the same t without the square (a linear ramp).
    Linear,
};

struct PhongLight {
    LightType type = LightType::Point;
    glm::vec4 ambient{0.0f};  // l_a: glTF lights have none
    glm::vec4 diffuse{0.0f};  // l_d
    glm::vec4 specular{0.0f}; // l_s
    // w = 0: xyz is the unit direction towards the light; w = 1: xyz is the position.
    glm::dvec4 position{0.0, 0.0, 1.0, 0.0};
    glm::dvec3 spotDirection{0.0, 0.0, -1.0}; // unit, the way the light shines
    float cosInnerCone = 1.0f;
    float cosOuterCone = 0.0f;
    // Attenuation 1 / (constant + linear d + quadratic d^2), times glTF's range window
    // clamp(1 - (d / range)^4, 0, 1) when range > 0
    // (KHR_lights_punctual's recommended window).
    float constantAttenuation = 1.0f;
    float linearAttenuation = 0.0f;
    float quadraticAttenuation = 0.0f;
    float range = 0.0f; // 0: unlimited
};

// Roughness r becomes a Phong exponent through the Blinn-Phong / Beckmann correspondence
// s_blinn = 2 / alpha^2 - 2 with alpha = r^2 (the same peak curvature as glTF's GGX lobe),
// divided by 4 because the thesis' lobe uses R.V, whose angle is about twice N.H's
// (cos(2x)^(s/4) ~ cos(x)^s near the peak); clamped to [0, 8192] so r = 0 stays finite. Below
// s = 1 (r > 0.76) the lobe keeps widening to a constant at r = 1: a least-squares fit of the
// lobe to GGX with multiple-scattering compensation (three.js r187, Turquin 2019) over view and
// light directions picks s = 0.6, 0 and 0 at r = 0.8, 0.9 and 1, close to s_blinn / 4 = 0.72,
// 0.26 and 0 (docs/materials.md, "The rough end").
float shininessFromRoughness(float roughness);

// The factor the specular colour carries on top of F0 for exponent s: (s + 2) / 2 for s >= 1.
// With l_s = E / pi (toPhongLight) the specular radiance is F0 E (s + 2) / (2 pi) (R.V)^s: the
// energy-conserving Phong lobe (Lafortune and Willems), whose peak F0 E (s_blinn + 8) / (8 pi)
// is the usual normalised Blinn-Phong and meets GGX's peak F0 E / (4 pi alpha^2) =
// F0 E (s_blinn + 2) / (8 pi) wherever a highlight is visible (s_blinn >> 8). Its directional
// albedo at normal view, 2 k / (s + 1), is (s + 2) / (s + 1): 1.5 at s = 1. Below s = 1 the
// factor is s + 1/2, continuous at 1 and 1/2 at s = 0, where the constant lobe F0 E / (2 pi)
// reflects exactly F0 of the light over the hemisphere, as energy-compensated GGX does (the
// fit above gives 0.5 at r = 1 and 0.9 at r = 0.8, where this gives 0.5 and 1.2).
float specularLobeScale(float shininess);

// The share of the light GGX's specular lobe reflects at normal view, its single-scattering
// energy E_ss (1 for smooth surfaces, 0.31 at roughness 1), tabulated at roughness 0, 0.1, ..., 1
// and interpolated linearly.
float singleScatteringEnergy(float roughness);

// The specular reflectance the classic colour m_s carries: F0 (E_ss + F0 (1 - E_ss)), the
// directional albedo of glTF's GGX with Turquin's multiple-scattering compensation (three.js's
// direct-light term) at normal view, per channel. A white metal keeps F0 = 1; a rough
// dielectric keeps E_ss of its F0 (0.04 x 0.33 at roughness 1), because light scattered more
// than once among the microfacets leaves a dielectric mostly as diffuse, not as highlight.
glm::vec3 specularReflectance(const glm::vec3& f0, float roughness);

// ((ior - 1) / (ior + 1))^2 (KHR_materials_ior): 0.04 at glTF's default 1.5 and for ior 0 (the
// extension's "no refraction") or an invalid value.
float dielectricF0(float ior);

// F0 of a dielectric: dielectricF0(ior) times KHR_materials_specular's colour factor, at most 1,
// times its specular factor (the glTF BRDF's dielectric_f0). ior 0 (the extension's "no
// refraction") counts as 1.5.
glm::vec3 dielectricSpecular(const Material& material);

// Metallic m splits the base colour c into a diffuse part m_d = c (1 - m) and a specular colour
// m_s = specularReflectance(F0) specularLobeScale(s) with F0 = mix(dielectricSpecular(), c, m)
// (the glTF BRDF's: 4% for a default dielectric, the base colour for a metal).
// m_d l_d N.L = c (1 - m) E / pi N.L is the glTF BRDF's Lambert term exactly.
// KHR_materials_transmission t scales m_d by 1 - t (the BRDF mixes the diffuse lobe with the
// transmission lobe by t: light that goes through is not reflected diffusely, so a lamp shade lit
// from inside does not burn white). Ambient = m_d (the thesis' GL_AMBIENT_AND_DIFFUSE): metals take
// no ambient, as in three.js, whose AmbientLight lights only the diffuse part
// (docs/threejs-comparison.md measured the alternative, m_a = c, at twice three.js's luminance on
// DamagedHelmet). Emission = emissive factor * strength. Unlit materials (KHR_materials_unlit) put
// the base colour in emission and nothing else. Texture values are not included: the shader
// multiplies them in per fragment, and with a metallicRoughness texture it recomputes m_a, m_d, m_s
// and s per texel with these formulas (shaders/common/material_mapping.glsl). docs/materials.md has
// the derivation.
PhongMaterial toPhongMaterial(const Material& material);

// Light colours from photometric intensity: l_d = l_s = colour * intensity / pi. A Lambert
// surface of albedo c under E lux reflects radiance c E / pi, and the classic diffuse term
// m_d l_d (N.L) has no 1/pi, so the pi moves into the light (the Khronos sample viewer uses
// the same units, so scenes look alike). Point and spot lights fall off with the inverse
// square of distance (quadratic attenuation 1) inside glTF's range window; directional lights
// do not fall off. `world` is the light node's world matrix.
PhongLight toPhongLight(const Light& light, const glm::dmat4& world);

// The spot factor for a direction whose cosine to the spot axis is cosAngle.
float spotFactor(const PhongLight& light, float cosAngle, SpotFalloff falloff);

// glTF's distance attenuation (with range window) at distance d.
float distanceAttenuation(const PhongLight& light, float d);

} // namespace penumbra
