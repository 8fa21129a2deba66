#pragma once
// The frame's lights, in the two orders the passes read them, and their GPU packing. GL-free.
//
// Scene order: the lights of Scene::activeNodes() (every parent before its children) whose node
// carries a valid light, then the default light when the frame gets one (DefaultLight.h). The
// shadow pass assigns its slots in this order (sceneLights(), lightIds()).
//
// Shader order, what phong.frag's light array holds (gpuLights(), frameLights()):
//     [0, maps2D)                   the light with 2D shadow slot i at index i
//     [maps2D, maps2D + cubes)      the light with cube slot j at index maps2D + j
//     [maps2D + cubes, size())      the unshadowed lights, in scene order
// The shader finds a light's shadow map from its index alone (SHADOW_MAPS_2D, SHADOW_CUBES), so
// no slot table goes to the GPU; readShadowFactors() and the clustered lists use this order too.
//
//     LightTable table; // kept between frames: a steady frame allocates nothing
//     table.gather(scene);
//     if (std::optional<PhongLight> light = defaultLight(table.size(), settings, camera))
//         table.addDefaultLight(*light);
//     ... the shadow pass gives each scene-order light its slot ...
//     for (size_t i = 0; i < table.size(); ++i) table.setShadow(i, shadowOf(i));
//     table.arrange(maps2D, cubes, frame.cameraPosition, settings.shadows.constantBias);
//     mainPass(table.gpuLights());

#include "render/GpuLight.h"
#include "render/core/LightClusters.h"
#include "render/core/LightShadow.h"

#include "scenegraph/PhongMapping.h"
#include "scenegraph/Scene.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace penumbra {

class LightTable {
public:
    using Shadow = LightShadow; // as the shadow pass assigned it

    // Scene order. gather() starts a new frame: the scene's lights, every one unshadowed.
    void gather(const Scene& scene);
    // Appends a light that is not the scene's (LightId::invalid(): it casts, at the default map
    // size).
    void addDefaultLight(const PhongLight& light);
    size_t size() const { return mSceneLights.size(); }
    bool empty() const { return mSceneLights.empty(); }
    const std::vector<PhongLight>& sceneLights() const { return mSceneLights; }
    const std::vector<LightId>& lightIds() const { return mLightIds; }

    // The shadow of scene-order light `sceneIndex` (< size()).
    void setShadow(size_t sceneIndex, const Shadow& shadow) { mShadows[sceneIndex] = shadow; }
    // Puts the lights in shader order and packs them: positions relative to `cameraPosition`
    // (as the shader sees them), each shadow's bias `constantBias`. Throws std::logic_error
    // when the shadows do not fill the slots [0, maps2D) and [0, cubes) exactly once each
    // (names the light, its slot and the counts).
    void arrange(size_t maps2D, size_t cubes, const glm::dvec3& cameraPosition, float constantBias);

    // Shader order (valid after arrange()).
    const std::vector<GpuLight>& gpuLights() const { return mGpuLights; }
    const std::vector<PhongLight>& frameLights() const { return mFrameLights; }
    size_t shaderIndex(size_t sceneIndex) const { return mShaderIndex[sceneIndex]; }
    size_t sceneIndex(size_t shaderIndex) const { return mSceneIndex[shaderIndex]; }
    // The clustered lists' input (LightClusters::build), indexed in shader order: the position
    // as the shader sees it and the range of a ranged point or spot light, else 0.
    const std::vector<LightClusters::Light>& clusterLights() const { return mClusterLights; }
    size_t rangedLightCount() const { return mRangedLights; }

    // Digest eq. 2.x light state in camera-relative world space, plus the light's shadow.
    static GpuLight pack(const PhongLight& light, const Shadow& shadow,
                         const glm::dvec3& cameraPosition, float constantBias);

private:
    void add(const PhongLight& light, LightId id);

    // Scene order.
    std::vector<PhongLight> mSceneLights;
    std::vector<LightId> mLightIds;
    std::vector<Shadow> mShadows;
    std::vector<size_t> mShaderIndex;
    // Shader order.
    std::vector<GpuLight> mGpuLights;
    std::vector<PhongLight> mFrameLights;
    std::vector<size_t> mSceneIndex;
    std::vector<LightClusters::Light> mClusterLights;
    size_t mRangedLights = 0;
};

} // namespace penumbra
