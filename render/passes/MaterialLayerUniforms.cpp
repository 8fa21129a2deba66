#include "render/passes/MaterialLayerUniforms.h"

#include "scenegraph/PhongMapping.h"
#include "shaders/common/bindings.glsl"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace penumbra {

namespace {

bool hasTexture(GpuScene& gpuScene, const TextureRef& ref, bool srgb) {
    return ref.valid() && gpuScene.texture(ref.texture, srgb) != 0;
}

// A layer's texture slot: texcoord -1 tells the shader the slot is empty (the factor alone).
void bindLayerSlot(GpuScene& gpuScene, GLuint program, GLint texcoord, GLint transform,
                   const TextureRef& ref, GLuint unit, bool srgb) {
    const bool present = hasTexture(gpuScene, ref, srgb);
    glProgramUniform1i(program, texcoord, present ? int(ref.texCoord) : -1);
    glProgramUniformMatrix3fv(program, transform, 1, GL_FALSE,
                              glm::value_ptr(ref.transform.matrix()));
    glBindTextureUnit(unit, present ? gpuScene.texture(ref.texture, srgb) : 0);
    glBindSampler(unit, present ? gpuScene.sampler(ref.texture) : 0);
}

} // namespace

uint32_t materialLayerFlags(GpuScene& gpuScene, const Material& material, bool hasTangents) {
    if (material.unlit)
        return 0;
    uint32_t flags = 0;
    if (material.clearcoat.present()) {
        flags |= PhongVariant::Clearcoat;
        if (hasTangents && hasTexture(gpuScene, material.clearcoat.normalTexture, false))
            flags |= PhongVariant::ClearcoatNormalMap;
    }
    if (material.sheen.present())
        flags |= PhongVariant::Sheen;
    if (material.transmission > 0.0f)
        flags |= PhongVariant::Transmission;
    if (material.diffuseTransmission.factor > 0.0f)
        flags |= PhongVariant::DiffuseTransmission;
    return flags;
}

void MaterialLayerUniforms::locate(GLuint program) {
    auto at = [program](const char* name) { return glGetUniformLocation(program, name); };
    auto slot = [&](const char* name) {
        const std::string base(name);
        return Slot{at((base + ".texcoord").c_str()), at((base + ".transform").c_str())};
    };
    mClearcoat = slot("uClearcoatSlot");
    mClearcoatRoughness = slot("uClearcoatRoughnessSlot");
    mClearcoatNormal = slot("uClearcoatNormalSlot");
    mSheenColor = slot("uSheenColorSlot");
    mSheenRoughness = slot("uSheenRoughnessSlot");
    mTransmission = slot("uTransmissionSlot");
    mThickness = slot("uThicknessSlot");
    mDiffuseTransmission = slot("uDiffuseTransmissionSlot");
    mClearcoatFactor = at("uClearcoatFactor");
    mClearcoatRoughnessFactor = at("uClearcoatRoughness");
    mClearcoatNormalScale = at("uClearcoatNormalScale");
    mSheenColorFactor = at("uSheenColor");
    mSheenRoughnessFactor = at("uSheenRoughness");
    mTransmissionFactor = at("uTransmissionFactor");
    mLayerMetallic = at("uLayerMetallic");
    mLayerBaseColor = at("uLayerBaseColor");
    mThicknessFactor = at("uThicknessFactor");
    mAttenuationPerUnit = at("uAttenuationPerUnit");
    mDiffuseTransmissionFactor = at("uDiffuseTransmissionFactor");
    mDiffuseTransmissionColor = at("uDiffuseTransmissionColor");
}

void MaterialLayerUniforms::set(GLuint program, GpuScene& gpuScene, const Material& material,
                                const PhongVariant& variant, GLint ambient, GLint diffuse,
                                GLint diffuseWeight) const {
    if (variant.has(PhongVariant::Clearcoat)) {
        const Clearcoat& c = material.clearcoat;
        glProgramUniform1f(program, mClearcoatFactor, c.factor);
        glProgramUniform1f(program, mClearcoatRoughnessFactor, c.roughness);
        bindLayerSlot(gpuScene, program, mClearcoat.texcoord, mClearcoat.transform, c.texture,
                      TEXTURE_CLEARCOAT, false);
        bindLayerSlot(gpuScene, program, mClearcoatRoughness.texcoord,
                      mClearcoatRoughness.transform, c.roughnessTexture,
                      TEXTURE_CLEARCOAT_ROUGHNESS, false);
        if (variant.has(PhongVariant::ClearcoatNormalMap)) {
            bindLayerSlot(gpuScene, program, mClearcoatNormal.texcoord, mClearcoatNormal.transform,
                          c.normalTexture, TEXTURE_CLEARCOAT_NORMAL, false);
            glProgramUniform1f(program, mClearcoatNormalScale, c.normalTexture.scale);
        }
    }
    if (variant.has(PhongVariant::Sheen)) {
        const Sheen& s = material.sheen;
        glProgramUniform3fv(program, mSheenColorFactor, 1, glm::value_ptr(s.color));
        glProgramUniform1f(program, mSheenRoughnessFactor, s.roughness);
        bindLayerSlot(gpuScene, program, mSheenColor.texcoord, mSheenColor.transform,
                      s.colorTexture, TEXTURE_SHEEN_COLOR, true);
        bindLayerSlot(gpuScene, program, mSheenRoughness.texcoord, mSheenRoughness.transform,
                      s.roughnessTexture, TEXTURE_SHEEN_ROUGHNESS, false);
    }
    if (variant.has(PhongVariant::Transmission)) {
        glProgramUniform1f(program, mTransmissionFactor, material.transmission);
        glProgramUniform1f(program, mLayerMetallic, material.metallicFactor);
        glProgramUniform3fv(program, mLayerBaseColor, 1,
                            glm::value_ptr(glm::vec3(material.baseColorFactor)));
        bindLayerSlot(gpuScene, program, mTransmission.texcoord, mTransmission.transform,
                      material.transmissionTexture, TEXTURE_TRANSMISSION, false);
        const Volume& v = material.volume;
        glProgramUniform1f(program, mThicknessFactor, v.thicknessFactor);
        bindLayerSlot(gpuScene, program, mThickness.texcoord, mThickness.transform,
                      v.thicknessTexture, TEXTURE_THICKNESS, false);
        // Beer-Lambert: T(d) = exp(-sigma d), sigma = -ln(c) / D, so T(1) = c^(1 / D).
        glm::vec3 perUnit(1.0f);
        if (v.attenuationDistance > 0.0f)
            perUnit = glm::pow(v.attenuationColor, glm::vec3(1.0f / v.attenuationDistance));
        glProgramUniform3fv(program, mAttenuationPerUnit, 1, glm::value_ptr(perUnit));
        if (hasTexture(gpuScene, material.transmissionTexture, false)) {
            Material opaque = material;
            opaque.transmission = 0.0f;
            const PhongMaterial phong = toPhongMaterial(opaque);
            glProgramUniform4fv(program, ambient, 1, glm::value_ptr(phong.ambient));
            glProgramUniform4fv(program, diffuse, 1, glm::value_ptr(phong.diffuse));
            glProgramUniform1f(program, diffuseWeight, 1.0f);
        }
    }
    if (variant.has(PhongVariant::DiffuseTransmission)) {
        const DiffuseTransmission& d = material.diffuseTransmission;
        glProgramUniform1f(program, mDiffuseTransmissionFactor, d.factor);
        glProgramUniform3fv(program, mDiffuseTransmissionColor, 1, glm::value_ptr(d.color));
        bindLayerSlot(gpuScene, program, mDiffuseTransmission.texcoord,
                      mDiffuseTransmission.transform, d.texture, TEXTURE_DIFFUSE_TRANSMISSION,
                      false);
    }
}

} // namespace penumbra
