#pragma once
// The layered material extensions' part of the forward pass (clearcoat, sheen, transmission and
// volume, diffuse transmission; shaders/common/material_layers.glsl): which variant flags a
// material needs, and their uniforms and textures. Kept apart from ForwardPhongPass so the base
// lobe's code stays as it was.

#include "render/GpuScene.h"
#include "render/passes/PhongVariant.h"
#include "scenegraph/Material.h"

#include "render/gl/GlHandle.h"

#include <cstdint>

namespace penumbra {

// The Clearcoat, ClearcoatNormalMap, Sheen, Transmission and DiffuseTransmission flags of a
// material (none for the rest, so their programs are the ones they were). A clearcoat normal
// map needs the primitive's tangents.
uint32_t materialLayerFlags(GpuScene& gpuScene, const Material& material, bool hasTangents);

class MaterialLayerUniforms {
public:
    // The uniform locations of a program (-1 for those its variant does not declare).
    void locate(GLuint program);
    // Sets a draw's layer uniforms and binds its layer textures. With a transmission texture it
    // also uploads m_a and m_d without the factor's 1 - t (the shader applies the texel's):
    // `ambient`, `diffuse` and `diffuseWeight` are the base program's locations.
    void set(GLuint program, GpuScene& gpuScene, const Material& material,
             const PhongVariant& variant, GLint ambient, GLint diffuse, GLint diffuseWeight) const;

private:
    struct Slot {
        GLint texcoord = -1, transform = -1;
    };
    Slot mClearcoat, mClearcoatRoughness, mClearcoatNormal, mSheenColor, mSheenRoughness;
    Slot mTransmission, mThickness, mDiffuseTransmission;
    GLint mClearcoatFactor = -1, mClearcoatRoughnessFactor = -1, mClearcoatNormalScale = -1;
    GLint mSheenColorFactor = -1, mSheenRoughnessFactor = -1;
    GLint mTransmissionFactor = -1, mLayerMetallic = -1, mLayerBaseColor = -1;
    GLint mThicknessFactor = -1, mAttenuationPerUnit = -1;
    GLint mDiffuseTransmissionFactor = -1, mDiffuseTransmissionColor = -1;
};

} // namespace penumbra
