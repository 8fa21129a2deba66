#include "PhongMapping.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace penumbra {

namespace {
constexpr float kDielectricF0 = 0.04f;
constexpr float kMinShininess = 0.0f;
constexpr float kMaxShininess = 8192.0f;
} // namespace

float shininessFromRoughness(float roughness) {
    const float r = std::clamp(std::isfinite(roughness) ? roughness : 1.0f, 0.0f, 1.0f);
    const float alpha = r * r;
    const float alpha2 = alpha * alpha;
    if (alpha2 < 2.0f / (4.0f * kMaxShininess + 2.0f)) // r -> 0 would divide by zero
        return kMaxShininess;
    const float blinn = 2.0f / alpha2 - 2.0f;
    return std::clamp(blinn / 4.0f, kMinShininess, kMaxShininess);
}

float singleScatteringEnergy(float roughness) {
    // E_ss at roughness 0, 0.1, ..., 1 (scripts/fit-rough-lobe.py --energy), linearly between.
    static constexpr float kEnergy[11] = {1.0000f, 0.9999f, 0.9983f, 0.9907f, 0.9678f, 0.9157f,
                                          0.8242f, 0.6976f, 0.5552f, 0.4197f, 0.3072f};
    const float r = std::clamp(std::isfinite(roughness) ? roughness : 1.0f, 0.0f, 1.0f) * 10.0f;
    const int i = std::min(int(r), 9);
    return kEnergy[i] + (kEnergy[i + 1] - kEnergy[i]) * (r - float(i));
}

glm::vec3 specularReflectance(const glm::vec3& f0, float roughness) {
    const float energy = singleScatteringEnergy(roughness);
    return f0 * (energy + f0 * (1.0f - energy));
}

float specularLobeScale(float shininess) {
    if (shininess < 1.0f)
        return shininess + 0.5f;
    return (shininess + 2.0f) / 2.0f;
}

float dielectricF0(float ior) {
    if (ior == 1.5f || !(ior >= 1.0f) || !std::isfinite(ior))
        return kDielectricF0; // ior 1.5 exactly, without the rounding of (0.5 / 2.5)^2
    const float r = (ior - 1.0f) / (ior + 1.0f);
    return r * r;
}

glm::vec3 dielectricSpecular(const Material& material) {
    const float f0 = dielectricF0(material.ior);
    if (material.specularColorFactor == glm::vec3(1.0f) && material.specularFactor == 1.0f)
        return glm::vec3(f0);
    const glm::vec3 colored =
        glm::min(glm::vec3(f0) * material.specularColorFactor, glm::vec3(1.0f));
    return colored * std::clamp(material.specularFactor, 0.0f, 1.0f);
}

PhongMaterial toPhongMaterial(const Material& material) {
    PhongMaterial out;
    const glm::vec4 base = material.baseColorFactor;
    if (material.unlit) {
        out.emission = base;
        out.diffuse = glm::vec4(0.0f, 0.0f, 0.0f, base.a);
        out.shininess = kMinShininess;
        return out;
    }
    const float metallic = std::clamp(material.metallicFactor, 0.0f, 1.0f);
    out.shininess = shininessFromRoughness(material.roughnessFactor);
    out.dielectricSpecular = dielectricSpecular(material);
    const glm::vec3 f0 = glm::mix(out.dielectricSpecular, glm::vec3(base), metallic);
    const float lobeNormalisation = specularLobeScale(out.shininess);
    out.diffuseWeight = 1.0f - std::clamp(material.transmission, 0.0f, 1.0f);
    out.diffuse = glm::vec4(glm::vec3(base) * ((1.0f - metallic) * out.diffuseWeight), base.a);
    out.ambient = out.diffuse; // GL_AMBIENT_AND_DIFFUSE
    out.baseColor = base;
    out.specular =
        glm::vec4(specularReflectance(f0, material.roughnessFactor) * lobeNormalisation, 1.0f);
    out.emission = glm::vec4(material.emissiveFactor * material.emissiveStrength, 1.0f);
    return out;
}

PhongLight toPhongLight(const Light& light, const glm::dmat4& world) {
    PhongLight out;
    out.type = light.type;
    const glm::vec3 radiance = light.color * light.intensity / std::numbers::pi_v<float>;
    out.diffuse = glm::vec4(radiance, 1.0f);
    out.specular = glm::vec4(radiance, 1.0f);
    out.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);

    const glm::dvec3 axis = glm::dvec3(world * glm::dvec4(0.0, 0.0, -1.0, 0.0));
    const double axisLength = glm::length(axis);
    out.spotDirection = axisLength > 0.0 ? axis / axisLength : glm::dvec3(0.0, 0.0, -1.0);
    if (light.type == LightType::Directional) {
        out.position = glm::dvec4(-out.spotDirection, 0.0);
        return out;
    }
    out.position = glm::dvec4(glm::dvec3(world[3]), 1.0);
    out.constantAttenuation = 0.0f;
    out.quadraticAttenuation = 1.0f;
    out.range = light.range > 0.0f ? light.range : 0.0f;
    if (light.type == LightType::Spot) {
        const float outer = std::clamp(light.outerConeAngle, 0.0f, std::numbers::pi_v<float> / 2);
        const float inner = std::clamp(light.innerConeAngle, 0.0f, outer);
        out.cosOuterCone = std::cos(outer);
        out.cosInnerCone = std::cos(inner);
    }
    return out;
}

float spotFactor(const PhongLight& light, float cosAngle, SpotFalloff falloff) {
    if (light.type != LightType::Spot)
        return 1.0f;
    // The extension's form: scale = 1 / max(eps, cos inner - cos outer); inner == outer
    // becomes a hard edge instead of a division by zero.
    const float scale = 1.0f / std::max(1e-4f, light.cosInnerCone - light.cosOuterCone);
    const float t = std::clamp((cosAngle - light.cosOuterCone) * scale, 0.0f, 1.0f);
    return falloff == SpotFalloff::Smooth ? t * t : t;
}

float distanceAttenuation(const PhongLight& light, float d) {
    if (light.type == LightType::Directional)
        return 1.0f;
    // Clamp d^2 away from zero so a surface at the light's position stays finite.
    const float denom = light.constantAttenuation + light.linearAttenuation * d +
                        light.quadraticAttenuation * std::max(d * d, 1e-8f);
    float attenuation = 1.0f / std::max(denom, 1e-8f);
    if (light.range > 0.0f) {
        const float ratio = d / light.range;
        attenuation *= std::clamp(1.0f - ratio * ratio * ratio * ratio, 0.0f, 1.0f);
    }
    return attenuation;
}

} // namespace penumbra
