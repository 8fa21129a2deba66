#include "render/core/LightTable.h"

#include "render/ShaderConstants.h"

#include <stdexcept>
#include <string>

namespace penumbra {

namespace {

constexpr size_t kNoLight = SIZE_MAX;

std::string slotName(const LightTable::Shadow& shadow) {
    return std::string(shadow.cube ? "cube" : "2D") + " shadow slot " + std::to_string(shadow.slot);
}

} // namespace

void LightTable::add(const PhongLight& light, LightId id) {
    mSceneLights.push_back(light);
    mLightIds.push_back(id);
    mShadows.emplace_back();
}

void LightTable::gather(const Scene& scene) {
    mSceneLights.clear();
    mLightIds.clear();
    mShadows.clear();
    for (NodeId id : scene.activeNodes()) {
        const Node& node = scene.node(id);
        if (!node.light.valid() || node.light.index() >= scene.lights.size())
            continue;
        add(toPhongLight(scene.lights[node.light.index()], scene.worldMatrix(id)), node.light);
    }
}

void LightTable::addDefaultLight(const PhongLight& light) {
    add(light, LightId::invalid());
}

void LightTable::arrange(size_t maps2D, size_t cubes, const glm::dvec3& cameraPosition,
                         float constantBias) {
    const size_t count = mSceneLights.size();
    mShaderIndex.resize(count);
    mSceneIndex.assign(count, kNoLight);
    mGpuLights.resize(count);
    mFrameLights.resize(count);
    const size_t shadowed = maps2D + cubes;
    size_t nextUnshadowed = shadowed;
    for (size_t i = 0; i < count; ++i) {
        const Shadow& shadow = mShadows[i];
        const size_t slots = shadow.cube ? cubes : maps2D;
        if (shadow.slot >= 0 && size_t(shadow.slot) >= slots)
            throw std::logic_error("LightTable::arrange(): light " + std::to_string(i) + " has " +
                                   slotName(shadow) + " but the frame has " +
                                   std::to_string(slots) + (shadow.cube ? " cube" : " 2D") +
                                   " maps");
        const size_t at = shadow.slot < 0 ? nextUnshadowed++
                          : shadow.cube   ? maps2D + size_t(shadow.slot)
                                          : size_t(shadow.slot);
        if (at >= count)
            throw std::logic_error("LightTable::arrange(): " + std::to_string(maps2D) + " 2D and " +
                                   std::to_string(cubes) + " cube maps but fewer of the " +
                                   std::to_string(count) + " lights have a slot");
        if (mSceneIndex[at] != kNoLight)
            throw std::logic_error("LightTable::arrange(): lights " +
                                   std::to_string(mSceneIndex[at]) + " and " + std::to_string(i) +
                                   " both have " + slotName(shadow));
        mShaderIndex[i] = at;
        mSceneIndex[at] = i;
        mGpuLights[at] = pack(mSceneLights[i], shadow, cameraPosition, constantBias);
        mFrameLights[at] = mSceneLights[i];
    }

    // Directional and unranged lights light every cluster.
    mClusterLights.resize(count);
    mRangedLights = 0;
    for (size_t i = 0; i < count; ++i) {
        const GpuLight& light = mGpuLights[i];
        const bool ranged = light.cone.w != float(LIGHT_DIRECTIONAL) && light.cone.z > 0.0f;
        mClusterLights[i] = {glm::dvec3(glm::vec3(light.position)), ranged ? light.cone.z : 0.0};
        mRangedLights += ranged ? 1 : 0;
    }
}

GpuLight LightTable::pack(const PhongLight& light, const Shadow& shadow,
                          const glm::dvec3& cameraPosition, float constantBias) {
    GpuLight gpu;
    if (light.position.w == 0.0)
        gpu.position = glm::vec4(glm::vec3(light.position), 0.0f);
    else
        gpu.position = glm::vec4(glm::vec3(glm::dvec3(light.position) - cameraPosition), 1.0f);
    gpu.spotDirection = glm::vec4(glm::vec3(light.spotDirection), 0.0f);
    gpu.ambient = light.ambient;
    gpu.diffuse = light.diffuse;
    gpu.specular = light.specular;
    const float type = light.type == LightType::Directional ? float(LIGHT_DIRECTIONAL)
                       : light.type == LightType::Point     ? float(LIGHT_POINT)
                                                            : float(LIGHT_SPOT);
    gpu.cone = glm::vec4(light.cosInnerCone, light.cosOuterCone, light.range, type);
    gpu.attenuation = glm::vec4(light.constantAttenuation, light.linearAttenuation,
                                light.quadraticAttenuation, 0.0f);
    gpu.shadow = glm::ivec4(shadow.slot, shadow.cube ? 1 : 0, 0, 0);
    gpu.shadowParams =
        glm::vec4(constantBias, shadow.normalOffset, shadow.nearPlane, shadow.farPlane);
    gpu.shadowMatrix = shadow.matrix;
    return gpu;
}

} // namespace penumbra
