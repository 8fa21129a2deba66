#pragma once
// The whole benchmark: per scene a baseline, the knob sweep, the preset candidates, the
// work-skipping checks and the scaling tables; results as CSV, Markdown and gnuplot PNGs in the
// output folder (docs/benchmark.md describes every column).

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::bench {

struct BenchOptions {
    std::filesystem::path output = "bench-out";
    // glTF-Sample-Assets folder. Empty: a scene that needs it (lamp, stress) is an error and
    // the run exits 1; the motion scene runs without its skinned model; the triangle scaling
    // table is left out.
    std::filesystem::path samples;
    std::vector<std::string> scenes{"demo", "lamp", "stress", "motion"};
    std::vector<std::string> sections{"sweep", "presets", "skipping", "scaling"};
    std::vector<std::string> presets{"fast", "balanced", "accurate"}; // what "presets" measures
    int width = 1280, height = 720;
    int warmupFrames = 3, frames = 15;
    int accumulationFrames = 64;
    double time = 1.3, fps = 30.0;
    size_t stressTriangles = 1'000'000;
    int device = 0;
    bool smoke = false; // sweep only the defaults and the shutter velocity source
    // Each measured PSNR also writes its per-pixel error (QualityProbe::evaluate()) to
    // <output>/errors/<scene>-<group>-<knob>-<value>.png.
    bool errorImages = false;
    // The generated city (scene "city", --city-tables).
    size_t cityBuildings = 10'000, cityLights = 256;
    bool cityVisibleOnly = false;
    bool cityTables = false;           // run only the city's scaling tables (CityTables.h)
    bool cityLightLists = false;       // only the lights walked per fragment (CityLightLists.h)
    bool cascadeTable = false;         // run only the city's shadow cascade table (CascadeTable.h)
    bool cityShadowsOnly = false;      // of those, only the shadowed street lamps table
    size_t cityFullLoopMax = 16;       // lights table: also the loop over every light up to this
    size_t cityMaxBuildings = 100'000; // buildings table: the largest city measured
};

// Returns the process exit status (0, or 1 after printing what failed).
[[nodiscard]] int runBenchmark(const BenchOptions& options);

} // namespace penumbra::bench
