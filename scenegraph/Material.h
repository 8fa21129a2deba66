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
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    bool unlit = false; // KHR_materials_unlit
    // Which TEXCOORD_n set a primitive with this material loads into its slots 0 and 1: sets 0
    // and 1 keep their own slot, a higher set (glTF Transform's palette adds TEXCOORD_2 to a
    // mesh that has two) takes the slot no texture of the material uses.
    std::array<uint32_t, 2> texcoordSets{0, 1};
};

} // namespace penumbra
