// penumbra-bench: the speed/accuracy benchmark (docs/benchmark.md). Sweeps the renderer's knobs
// on fixed scenes at 1280x720, times every pass over many frames and measures each
// configuration's error against ground truth (Embree shadows, accumulated motion blur).
//
//     penumbra-bench --samples ../glTF-Sample-Assets -o bench-out          # the full run
//     penumbra-bench --smoke -o /tmp/bench                                 # one tiny config

#include "BenchmarkRun.h"
#include "CityLightLists.h"

#include "common/CommandLine.h"
#include "common/SettingsOptions.h"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <exception>
#include <iostream>

using namespace penumbra::bench;

namespace {

// What to measure and how: the scenes, sections and presets, the image size, the frame counts,
// the scene time, the device, the error images.
void addRunOptions(CLI::App& app, BenchOptions& options) {
    app.add_option("-o,--output", options.output, "folder for results.csv, results.md, *.png")
        ->capture_default_str();
    app.add_option("--samples", options.samples,
                   "glTF-Sample-Assets folder (default $PENUMBRA_SAMPLE_ASSETS); the lamp and "
                   "stress scenes need it, the motion scene adds its running Fox from it");
    app.add_option("--scenes", options.scenes,
                   "scenes: demo lamp stress city motion motion-heldout (the second long-motion "
                   "scene, not in the default run)")
        ->delimiter(',')
        ->check(CLI::IsMember({"demo", "lamp", "stress", "city", "motion", "motion-heldout"}))
        ->capture_default_str();
    app.add_option("--sections", options.sections,
                   "what to run: sweep blur presets balanced defaults skipping scaling "
                   "(balanced: the balanced preset's candidates; defaults: the defaults chosen "
                   "on one scene and their neighbours; neither in the default run)")
        ->delimiter(',')
        ->check(CLI::IsMember(
            {"sweep", "blur", "presets", "balanced", "defaults", "skipping", "scaling"}))
        ->capture_default_str();
    app.add_option("--presets", options.presets, "which presets the presets section measures")
        ->delimiter(',')
        ->check(CLI::IsMember({"fast", "balanced", "accurate"}))
        ->capture_default_str();
    // The image size's range and message are the settings schema's, as in penumbra-render.
    using penumbra::settings_options::rangeValidator;
    app.add_option("--width", options.width, "image width in pixels")
        ->capture_default_str()
        ->check(rangeValidator(*penumbra::findSetting("width")));
    app.add_option("--height", options.height, "image height in pixels")
        ->capture_default_str()
        ->check(rangeValidator(*penumbra::findSetting("height")));
    app.add_option("--warmup", options.warmupFrames, "untimed frames per configuration")
        ->capture_default_str()
        ->check(CLI::Range(0, 1000));
    app.add_option("--frames", options.frames, "timed frames per configuration")
        ->capture_default_str()
        ->check(CLI::Range(1, 100000));
    app.add_option("--accumulation", options.accumulationFrames,
                   "sub-frames K of the motion-blur reference")
        ->capture_default_str()
        ->check(CLI::Range(1, 4096));
    app.add_option("--time", options.time, "scene time of the evaluated frame")
        ->capture_default_str();
    app.add_option("--fps", options.fps)->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--stress-triangles", options.stressTriangles,
                   "triangle budget of the stress scene")
        ->capture_default_str();
    app.add_option("--device", options.device, "EGL device index")->capture_default_str();
    app.add_flag("--error-images", options.errorImages,
                 "write each measured PSNR's per-pixel error (RMS over RGB of the display values, "
                 "x8, white = 1/8 or more) to OUTPUT/errors/SCENE-GROUP-KNOB-VALUE.png");
}

// The city scene's size and lights, and the tables that measure only the city (each one
// instead of the whole run).
void addCityOptions(CLI::App& app, BenchOptions& options) {
    app.add_option("--city-buildings", options.cityBuildings,
                   "buildings of the city scene (one node each)")
        ->capture_default_str()
        ->check(CLI::Range(size_t(1), size_t(1'000'000)));
    app.add_option("--city-lights", options.cityLights,
                   "street lights (range 10 m) of the city scene; in --city-tables, of the "
                   "buildings table")
        ->capture_default_str()
        ->check(CLI::Range(size_t(0), size_t(100'000)));
    app.add_flag("--city-visible-only", options.cityVisibleOnly,
                 "the city scene holds only the buildings its camera sees");
    app.add_flag("--city-tables", options.cityTables,
                 "only the city's scaling tables (lights 0..1024 at --city-buildings, buildings "
                 "1k..--city-max-buildings with culling on/off and visible-only), as Markdown");
    app.add_flag("--city-light-lists", options.cityLightLists,
                 "only count, per fragment of the city's street view, the lights the clustered "
                 "lists hand the main pass against those reaching it (16..1024 lights, no GL, "
                 "no timing), as Markdown");
    app.add_flag("--cascade-table", options.cascadeTable,
                 "only the city's shadow cascade table (cascades 1..4 x map 1024..4096: the "
                 "sun's misclassified pixels against Embree at the street camera, shadow and "
                 "main pass times driving down the street), as Markdown");
    app.add_flag("--city-shadows-only", options.cityShadowsOnly,
                 "with --city-tables: only the shadowed street lamps table (0..16 casting)");
    app.add_option("--city-full-loop-max", options.cityFullLoopMax,
                   "lights table: also measure the unclustered loop up to this many lights")
        ->capture_default_str()
        ->check(CLI::Range(size_t(0), size_t(1024)));
    app.add_option("--city-max-buildings", options.cityMaxBuildings,
                   "buildings table: the largest city measured")
        ->capture_default_str()
        ->check(CLI::Range(size_t(1'000), size_t(100'000)));
}

// --smoke: the tiny run CI makes (the flag's help says what it sets).
void useSmokeRun(BenchOptions& options) {
    options.smoke = true;
    options.scenes = {"demo"};
    options.sections = {"sweep"};
    options.width = 160;
    options.height = 90;
    options.warmupFrames = 1;
    options.frames = 2;
    options.accumulationFrames = 8;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Measure Penumbra's speed/accuracy trade: per-pass GPU times and errors against "
                 "ground truth for every knob"};
    BenchOptions options;
    if (const char* samples = std::getenv("PENUMBRA_SAMPLE_ASSETS"))
        options.samples = samples;
    addRunOptions(app, options);
    addCityOptions(app, options);
    bool smoke = false;
    app.add_flag("--smoke", smoke,
                 "one tiny run for CI: the bundled scene at 160x90, the defaults and the shutter "
                 "velocity source, 1+2 frames, K=8");
    if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
        return *exitCode;
    if (smoke)
        useSmokeRun(options);
    try {
        if (options.cityLightLists)
            return runCityLightLists(options);
        return runBenchmark(options);
    } catch (const std::exception& e) {
        // A shader that does not build, a driver failure: a message and exit 1, not an abort.
        std::cerr << "penumbra-bench: " << e.what() << "\n";
        return 1;
    }
}
