#pragma once
// The scenes the benchmark measures, built from files on disk (no GL):
// - the stress scene: a grid of Khronos sample models (DamagedHelmet, Duck, Fox) on a ground
//   plane, each instance spinning, sized to a triangle budget (10k .. 1M for the scaling table);
// - any scene with a ring of extra point lights (the light-count scaling table);
// - the city: a grid of box buildings with ranged street lights, seen from street level, for the
//   tables of cost against lights, nodes and the visible fraction (culling, clustered lights).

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
[[nodiscard]] std::optional<Scene> buildStressScene(const std::filesystem::path& samples,
                                                    size_t targetTriangles, std::string& error,
                                                    StressSceneInfo* info = nullptr);

// Adds `count` point lights that cast no shadows on a ring above the scene's bounds, together
// lighting the centre with about 1.5 lux whatever the count.
void addLightRing(Scene& scene, size_t count);

struct CitySceneOptions {
    size_t buildings = 10'000; // 1 .. 1'000'000
    size_t lights = 256;       // ranged point lights along the streets, 0 .. 100'000
    // Only the buildings the street camera sees (at `aspect`), so the main pass of the full city
    // can be read against the one of a scene holding just what is visible.
    bool visibleOnly = false;
    double aspect = 16.0 / 9.0;
};

struct CitySceneInfo {
    size_t buildings = 0;        // in the scene
    size_t visibleBuildings = 0; // of the full city's, inside the camera's view frustum
    size_t lights = 0;           // ranged point lights (the sun not counted)
    double extent = 0.0;         // metres across the grid
};

// A square grid of box buildings on 12 m cells (8 m footprints, 4 m streets), one node each,
// heights 6..40 m from a fixed hash of the cell (deterministic: the same scene on every run),
// three materials; a ground plane; a sun (3 lux, casting); `lights` point lights 5 m above the
// streets (at the intersections nearest a point 40 m ahead of the camera first, then mid-blocks),
// range 10 m (KHR_lights_punctual: nothing beyond it), 120 cd, casting no shadows; one camera at
// 1.7 m in a street near the centre looking along it, 0.8 rad field of view, far plane 300 m (at
// 10 000 buildings it sees about 4% of them).
Scene buildCityScene(const CitySceneOptions& options, CitySceneInfo* info = nullptr);

} // namespace penumbra
