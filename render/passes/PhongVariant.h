#pragma once
// Which build of phong.vert/phong.frag a draw needs: the features its material and primitive
// use and the lights and shadow maps of the frame, as #defines (the shaders' header lists
// them). A variant declares and reads only what it uses, so an untextured material's program
// has no texture samplers and a frame without point lights no cube-map code.
//
// To add a feature: a Flag bit and its define name in PhongVariant.cpp's table, and the
// #ifdef in the shaders; the key, the cache and the defines follow from the table.

#include "render/core/RenderSettings.h"
#include "render/core/ShaderSource.h"

#include <cstdint>
#include <vector>

namespace penumbra {

struct PhongVariant {
    enum Flag : uint32_t {
        // per material and primitive
        BaseColorTexture = 1u << 0,
        EmissiveTexture = 1u << 1,
        NormalMap = 1u << 2, // a normal texture and tangents
        VertexColors = 1u << 3,
        AlphaMask = 1u << 4,
        AlphaBlend = 1u << 5,
        Unlit = 1u << 6,
        DoubleSided = 1u << 7,
        // per frame
        DirectionalLights = 1u << 8,
        PointLights = 1u << 9,
        SpotLights = 1u << 10,
        ShutterVelocity = 1u << 11,    // velocity source `shutter` (open/close matrices)
        ShadowFactorOutput = 1u << 12, // RenderSettings::shadowFactorOutput
        AdaptivePcf = 1u << 13,        // ShadowSettings::adaptivePcf
        // per draw: deformed geometry (render/DeformationBuffers.h)
        Skinning = 1u << 14,
        MorphTargets = 1u << 15,
        Instancing = 1u << 16,
        // per frame: clustered light lists (render/core/LightClusters.h)
        ClusteredLights = 1u << 17,
        // per frame: more than MAX_SHADOW_CUBES point shadows, all in one cube-map array
        ShadowCubeArray = 1u << 18,
        // per primitive: points or lines, drawn unlit in the base colour (docs/rendering.md,
        // "Points and lines")
        PointsAndLines = 1u << 19,
        // per material: the layered extensions (common/material_layers.glsl, docs/materials.md)
        Clearcoat = 1u << 20,          // KHR_materials_clearcoat
        ClearcoatNormalMap = 1u << 21, // its clearcoatNormalTexture, with tangents
        Sheen = 1u << 22,              // KHR_materials_sheen
        Transmission = 1u << 23,       // KHR_materials_transmission (+ _volume): see-through
        // per material (high bits, so the blocks above can grow)
        MetallicRoughnessTexture = 1u << 24,
        OcclusionTexture = 1u << 25,
        SpecularTexture = 1u << 26,      // KHR_materials_specular's specularTexture
        SpecularColorTexture = 1u << 27, // KHR_materials_specular's specularColorTexture
        // per frame: the display value straight into the 8-bit target, tone mapped with
        // `toneMapping`; no velocity output (a frame that neither blurs nor keeps its HDR image)
        DisplayOutput = 1u << 28,
        // per material: KHR_materials_diffuse_transmission
        DiffuseTransmission = 1u << 29,
        // per frame: RenderSettings::specularLobes 2, the second lobe fitted to GGX's tail (bit 31
        // is still free)
        SpecularTail = 1u << 30,
    };
    // The layered extensions' flags: an unlit material draws none of them.
    static constexpr uint32_t kLayerFlags =
        Clearcoat | ClearcoatNormalMap | Sheen | Transmission | DiffuseTransmission;
    // What an unlit variant drops: it reads no light.
    static constexpr uint32_t kLightFlags =
        DirectionalLights | PointLights | SpotLights | ClusteredLights | SpecularTail;
    // What a points-and-lines variant drops besides the light: they have no surface to shade
    // or to face the camera with.
    static constexpr uint32_t kSurfaceFlags = EmissiveTexture | NormalMap | Unlit | DoubleSided |
                                              MetallicRoughnessTexture | OcclusionTexture |
                                              SpecularTexture | SpecularColorTexture | kLayerFlags;

    uint32_t flags = 0;
    int shadowMaps2D = 0; // 0..MAX_SHADOW_MAPS_2D
    int shadowCubes = 0;  // 0..MAX_SHADOW_CUBES, or 0..128 with ShadowCubeArray
    // 0, or 2..kMaxShadowCascades: 2D map 0 is a cascaded directional light's atlas
    // (SHADOW_CASCADES, shaders/common/shadow_cascades.glsl).
    int shadowCascades = 0;
    PcfMode pcf = PcfMode::Grid16;
    ToneMapping toneMapping = ToneMapping::Clamp; // read with DisplayOutput only
    // The frame's light count as a constant (LIGHT_COUNT), so the JIT unrolls the light loop;
    // 0: the count is the uniform uLightCount (frames with more than kMaxConstantLights).
    int constantLights = 0;
    static constexpr int kMaxConstantLights = 8;

    bool has(Flag flag) const { return (flags & flag) != 0; }
    // Unlit surfaces, points and lines read no light: their variant drops the frame's light and
    // shadow features (points and lines also every surface feature, kSurfaceFlags).
    PhongVariant normalized() const;
    bool readsLight() const { return !has(Unlit) && !has(PointsAndLines); }
    // A unique number per variant (flags, map and cascade counts, PCF mode, tone mapping), for
    // caches.
    uint64_t key() const;
    std::vector<ShaderDefine> defines() const;
};

} // namespace penumbra
