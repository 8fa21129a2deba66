#include "render/passes/PhongVariant.h"
#include "render/ShaderConstants.h"

#include "render/passes/DisplayPass.h"

#include <string>

namespace penumbra {

namespace {

struct FlagDefine {
    PhongVariant::Flag flag;
    const char* define;
};

constexpr FlagDefine kFlagDefines[] = {
    {PhongVariant::BaseColorTexture, "BASE_COLOR_TEXTURE"},
    {PhongVariant::EmissiveTexture, "EMISSIVE_TEXTURE"},
    {PhongVariant::NormalMap, "NORMAL_MAP"},
    {PhongVariant::VertexColors, "VERTEX_COLORS"},
    {PhongVariant::AlphaMask, "ALPHA_MASK"},
    {PhongVariant::AlphaBlend, "ALPHA_BLEND"},
    {PhongVariant::Unlit, "UNLIT"},
    {PhongVariant::DoubleSided, "DOUBLE_SIDED"},
    {PhongVariant::DirectionalLights, "DIRECTIONAL_LIGHTS"},
    {PhongVariant::PointLights, "POINT_LIGHTS"},
    {PhongVariant::SpotLights, "SPOT_LIGHTS"},
    {PhongVariant::ShutterVelocity, "SHUTTER_VELOCITY"},
    {PhongVariant::ShadowFactorOutput, "SHADOW_FACTOR_OUTPUT"},
    {PhongVariant::AdaptivePcf, "ADAPTIVE_PCF"},
    {PhongVariant::Skinning, "SKINNING"},
    {PhongVariant::MorphTargets, "MORPH_TARGETS"},
    {PhongVariant::Instancing, "INSTANCING"},
    {PhongVariant::ClusteredLights, "CLUSTERED_LIGHTS"},
    {PhongVariant::ShadowCubeArray, "SHADOW_CUBE_ARRAY"},
    {PhongVariant::PointsAndLines, "POINTS_AND_LINES"},
    {PhongVariant::SpecularTail, "SPECULAR_TAIL"},
    {PhongVariant::MetallicRoughnessTexture, "METALLIC_ROUGHNESS_TEXTURE"},
    {PhongVariant::OcclusionTexture, "OCCLUSION_TEXTURE"},
    {PhongVariant::SpecularTexture, "SPECULAR_TEXTURE"},
    {PhongVariant::SpecularColorTexture, "SPECULAR_COLOR_TEXTURE"},
    {PhongVariant::DisplayOutput, "DISPLAY_OUTPUT"},
    {PhongVariant::Clearcoat, "CLEARCOAT"},
    {PhongVariant::ClearcoatNormalMap, "CLEARCOAT_NORMAL_MAP"},
    {PhongVariant::Sheen, "SHEEN"},
    {PhongVariant::Transmission, "TRANSMISSION"},
    {PhongVariant::DiffuseTransmission, "DIFFUSE_TRANSMISSION"},
};

} // namespace

PhongVariant PhongVariant::normalized() const {
    if (readsLight())
        return *this;
    PhongVariant unlit = *this;
    unlit.flags &= ~(kLightFlags | ShadowCubeArray | kLayerFlags);
    if (has(PointsAndLines))
        unlit.flags &= ~(kSurfaceFlags | AdaptivePcf);
    unlit.shadowMaps2D = 0;
    unlit.shadowCubes = 0;
    unlit.shadowCascades = 0;
    unlit.pcf = PcfMode::Grid16;
    unlit.constantLights = 0;
    return unlit;
}

uint64_t PhongVariant::key() const {
    return uint64_t(flags) | uint64_t(shadowMaps2D & 0xf) << 32 |
           uint64_t(shadowCascades & 0xf) << 36 | uint64_t(shadowCubes & 0xff) << 40 |
           uint64_t(int(pcf) & 0xff) << 48 |
           uint64_t(has(DisplayOutput) ? int(toneMapping) & 0x3 : 0) << 56 |
           uint64_t(constantLights & 0x3f) << 58;
}

std::vector<ShaderDefine> PhongVariant::defines() const {
    std::vector<ShaderDefine> defines;
    for (const FlagDefine& entry : kFlagDefines) {
        if (has(entry.flag))
            defines.push_back({entry.define, "1"}); // "1": both #ifdef and #if work
    }
    if (has(DisplayOutput))
        defines.push_back(
            {"TONE_MAPPING", std::string(DisplayPass::toneMappingDefine(toneMapping))});
    if (readsLight()) {
        // PcfMode equals the PCF_* values (render/ShaderConstants.h).
        defines.push_back({"PCF_MODE", std::to_string(int(pcf))});
        defines.push_back({"SHADOW_MAPS_2D", std::to_string(shadowMaps2D)});
        defines.push_back({"SHADOW_CUBES", std::to_string(shadowCubes)});
        if (shadowCascades > 1)
            defines.push_back({"SHADOW_CASCADES", std::to_string(shadowCascades)});
        if (constantLights > 0)
            defines.push_back({"LIGHT_COUNT", std::to_string(constantLights)});
    }
    return defines;
}

} // namespace penumbra
