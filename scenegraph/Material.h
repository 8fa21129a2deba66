#pragma once
// glTF 2.0 metallic-roughness material, as written in the file. PhongMapping.h turns it into
// the classic ambient/diffuse/specular/emission/shininess state the renderer shades with.

#include "Ids.h"

#include <glm/glm.hpp>

#include <array>
#include <string>

namespace penumbra {

enum class AlphaMode { Opaque, Mask, Blend };

// KHR_texture_transform: uv' = T(offset) * R(rotation) * S(scale) * uv, with R's rows
// [cos, sin] and [-sin, cos] (uv (1, 0) turned by +90 degrees becomes (0, -1)).
struct TextureTransform {
    glm::vec2 offset{0.0f};
    float rotation = 0.0f; // radians, counter-clockwise as the image is seen (v points down)
    glm::vec2 scale{1.0f};

    bool isIdentity() const {
        return offset == glm::vec2(0.0f) && rotation == 0.0f && scale == glm::vec2(1.0f);
    }
    // The 3x3 matrix the extension defines (column-major, for [u v 1]).
    glm::mat3 matrix() const;
};

struct TextureRef {
    TextureId texture; // invalid: no texture in this slot
    // The primitive's texture coordinate slot, 0 or 1, that holds this texture's TEXCOORD_n
    // set (Material::texcoordSets; the transform's texCoord overrides the textureInfo's).
    uint32_t texCoord = 0;
    TextureTransform transform;
    float scale = 1.0f; // normalTexture.scale or occlusionTexture.strength; 1 elsewhere

    bool valid() const { return texture.valid(); }
};

// KHR_materials_clearcoat: a clear dielectric coat (ior 1.5) over the base, with its own
// roughness and normal. docs/materials.md, "Clearcoat", says what the renderer draws.
struct Clearcoat {
    float factor = 0.0f;         // clearcoatFactor, times clearcoatTexture's R
    TextureRef texture;          // R
    float roughness = 0.0f;      // clearcoatRoughnessFactor, times clearcoatRoughnessTexture's G
    TextureRef roughnessTexture; // G
    TextureRef normalTexture;    // scale in TextureRef::scale

    bool present() const { return factor > 0.0f; }
};

// KHR_materials_sheen: back-scattering fibres (velvet, cloth), drawn as a rim term.
struct Sheen {
    glm::vec3 color{0.0f}; // sheenColorFactor, times sheenColorTexture's RGB (sRGB)
    TextureRef colorTexture;
    float roughness = 0.0f; // sheenRoughnessFactor, times sheenRoughnessTexture's A
    TextureRef roughnessTexture;

    bool present() const { return color != glm::vec3(0.0f); }
};

// KHR_materials_volume: the medium inside a transmissive surface; Beer-Lambert attenuation over
// the thickness (model units).
struct Volume {
    float thicknessFactor = 0.0f; // times thicknessTexture's G
    TextureRef thicknessTexture;
    float attenuationDistance = 0.0f; // 0: infinite (no attenuation); the file's is > 0
    glm::vec3 attenuationColor{1.0f};

    bool attenuates() const { return attenuationDistance > 0.0f && thicknessFactor > 0.0f; }
};

// KHR_materials_iridescence: a thin film's interference colours. Read, not drawn (warning).
struct Iridescence {
    float factor = 0.0f;
    TextureRef texture; // R
    float ior = 1.3f;
    float thicknessMinimum = 100.0f; // nanometres
    float thicknessMaximum = 400.0f;
    TextureRef thicknessTexture; // G, between minimum and maximum
};

// KHR_materials_anisotropy: GGX's roughness stretched along a direction in the tangent plane.
struct Anisotropy {
    float strength = 0.0f;
    float rotation = 0.0f; // radians, from the tangent towards the bitangent
    TextureRef texture;    // RG direction, B strength
};

// KHR_materials_diffuse_transmission: diffuse light through thin surfaces (leaves, paper).
struct DiffuseTransmission {
    float factor = 0.0f; // times diffuseTransmissionTexture's A
    TextureRef texture;
    glm::vec3 color{1.0f}; // times diffuseTransmissionColorTexture's RGB (sRGB)
    TextureRef colorTexture;
};

struct Material {
    std::string name;
    glm::vec4 baseColorFactor{1.0f};
    TextureRef baseColorTexture;
    float metallicFactor = 1.0f;
    float roughnessFactor = 1.0f;
    TextureRef metallicRoughnessTexture;
    TextureRef normalTexture;
    TextureRef occlusionTexture;
    glm::vec3 emissiveFactor{0.0f};
    float emissiveStrength = 1.0f; // KHR_materials_emissive_strength
    TextureRef emissiveTexture;
    float ior = 1.5f;                    // KHR_materials_ior (1.5: glTF's dielectric F0 0.04)
    float specularFactor = 1.0f;         // KHR_materials_specular
    glm::vec3 specularColorFactor{1.0f}; // KHR_materials_specular
    TextureRef specularTexture;          // KHR_materials_specular: A times specularFactor
    TextureRef specularColorTexture;     // KHR_materials_specular: RGB (sRGB) times the colour
    float transmission = 0.0f;           // KHR_materials_transmission's factor
    TextureRef transmissionTexture;      // KHR_materials_transmission: R times the factor
    Clearcoat clearcoat;
    Sheen sheen;
    Volume volume;
    Iridescence iridescence;
    Anisotropy anisotropy;
    float dispersion = 0.0f; // KHR_materials_dispersion (read; no refraction to disperse)
    DiffuseTransmission diffuseTransmission;
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false; // KHR_materials_unlit
    // Which TEXCOORD_n set a primitive with this material loads into its slots 0 and 1: sets 0
    // and 1 keep their own slot, a higher set (glTF Transform's palette adds TEXCOORD_2 to a
    // mesh that has two) takes the slot no texture of the material uses.
    std::array<uint32_t, 2> texcoordSets{0, 1};

    // Whether the renderer draws it with the blended surfaces, after the opaque ones: BLEND
    // alpha, or see-through (KHR_materials_transmission, docs/materials.md).
    bool drawnBlended() const {
        return alphaMode == AlphaMode::Blend || (transmission > 0.0f && !unlit);
    }
};

} // namespace penumbra
