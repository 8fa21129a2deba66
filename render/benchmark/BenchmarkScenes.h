#pragma once
// The scenes the benchmark measures, built from files on disk (no GL):
// - the stress scene: a grid of Khronos sample models (DamagedHelmet, Duck, Fox) on a ground
//   plane, each instance spinning, sized to a triangle budget (10k .. 1M for the scaling table);
// - any scene with a ring of extra point lights (the light-count scaling table).

#include "scenegraph/Scene.h"

#include <filesystem>
#include <optional>
#include <string>

namespace penumbra {

struct StressSceneInfo {
    size_t helmets = 0, ducks = 0, foxes = 0;
    size_t triangles = 0;
};

// `samples` is a glTF-Sample-Assets folder (its Models/ holds DamagedHelmet, Duck and Fox as
// .glb). Instances are chosen largest first until the next would pass `targetTriangles`, laid
// out on a square grid of 2.5-unit cells, each scaled to fit its cell and turning once every
// 4 s about its vertical axis (phase by cell). One sun (casting), a camera looking down the
// grid's diagonal. Returns nullopt with `error` naming the file that failed to load.
std::optional<Scene> buildStressScene(const std::filesystem::path& samples, size_t targetTriangles,
                                      std::string& error, StressSceneInfo* info = nullptr);

// Adds `count` point lights that cast no shadows on a ring above the scene's bounds, together
// lighting the centre with about 1.5 lux whatever the count.
void addLightRing(Scene& scene, size_t count);

} // namespace penumbra
