#pragma once
// The scenes the benchmark measures, built from files on disk (no GL):
// - the stress scene: a grid of Khronos sample models (DamagedHelmet, Duck, Fox) on a ground
//   plane, each instance spinning, sized to a triangle budget (10k .. 1M for the scaling table);
// - any scene with a ring of extra point lights (the light-count scaling table);
// - the city: a grid of box buildings with ranged street lights, seen from street level, for the
//   tables of cost against lights, nodes and the visible fraction (culling, clustered lights);
// - the motion scene: long, fast motion (a camera pan, spinning and approaching boxes, a running
//   Fox) over checkered surfaces, where the motion blur's knobs change its error; and a second,
//   held-out one that differs in every choice, to check the knobs chosen on the first.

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
    size_t shadowedLights = 0; // the first this many of them cast shadows (the rest do not)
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
// range 10 m (KHR_lights_punctual: nothing beyond it), 120 cd, the first `shadowedLights` casting
// shadows, the others none; one camera at
// 1.7 m in a street near the centre looking along it, 0.8 rad field of view, far plane 300 m (at
// 10 000 buildings it sees about 4% of them).
Scene buildCityScene(const CitySceneOptions& options, CitySceneInfo* info = nullptr);

struct MotionSceneInfo {
    size_t spinners = 0;
    std::string skinnedModel; // empty: no sample models given
    size_t triangles = 0;
};

// A 16 x 16 m room (checkered floor and 4 m walls, squares of 0.5 m, no ceiling) seen from its
// centre at 1.6 m by a camera turning right at 1.5 rad/s (yfov 0.8, near 0.1, far 60); 8
// checkered unit boxes 3-5 m around it each turning once per 0.8 s (about +y or a tilted axis);
// a box coming at the camera along its heading at 1.3 s (the benchmark's evaluated frame), 11 m
// to 1.5 m over 0 .. 1.9 s; one sun (casting). Every animation covers 0 .. 4 s. With `samples`
// (a glTF-Sample-Assets folder) also the Fox, its Run cycle repeated, crossing that view 4 m away
// at 3 m/s. At 1280x720 and 30 fps with the default shutter, the pan alone blurs every pixel by
// about 21 pixels. Returns nullopt with `error` naming the file that failed.
std::optional<Scene> buildMotionScene(const std::filesystem::path& samples, std::string& error,
                                      MotionSceneInfo* info = nullptr);

// A second long-motion scene, held out: the presets' knobs were chosen on the motion scene, so
// their figures here say whether the choice carries to motion it was not made on
// (tests/benchmark/CheckHeldOutMotion.cmake, docs/benchmark.md). Differs in every choice: a
// 20 x 12 m hall (3 m walls, squares of 0.4 m), a camera at 1.3 m turning left at 1.3 rad/s,
// pitched down 0.12 rad and travelling sideways at 0.8 m/s; 6 checkered boxes of 0.6-1.3 m
// turning once per 0.6-1.4 s about x, z and tilted axes; a box moving up and down 3.5 m ahead
// and a slab crossing 5 m away at 4 m/s against the pan; the sun from another side. No sample
// models: the same scene with or without PENUMBRA_SAMPLE_ASSETS. Every animation covers 0..4 s.
Scene buildHeldOutMotionScene(MotionSceneInfo* info = nullptr);

} // namespace penumbra
