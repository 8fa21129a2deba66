#pragma once
// Times a renderer configuration over many frames: warm-up frames first (shader variants built,
// maps and targets allocated), then per-pass GPU times (timestamp queries) and the frame's wall
// time (render() to glFinish()), summarised as median and 10th/90th percentiles. Two
// configurations compared against each other are timed interleaved (measurePairedFrames), so a
// slow stretch of the shared machine falls on both and their ratio survives it.

#include "render/Renderer.h"
#include "render/benchmark/Statistics.h"
#include "render/sequence/CameraSource.h"

#include <string>
#include <vector>

namespace penumbra {

struct MeasureOptions {
    int warmupFrames = 3;
    int frames = 15;
    double startTime = 0.0; // scene time of the first warm-up frame
    double fps = 30.0;
    // Moving: frame i is at startTime + i / fps, with the previous frame as history, so the
    // animation plays and caches see motion. Still: every frame at startTime with no motion.
    bool moving = true;
    // Every frame renders its shadow maps again (Renderer::redrawShadowMaps()), as if the casters
    // moved: the shadow pass's cost in a still scene.
    bool redrawShadows = false;
    // Optional: the program's count of heap allocations so far (penumbra-bench counts its
    // operator new); the allocations made inside Renderer::render() per timed frame are reported.
    size_t (*heapAllocations)() = nullptr;
};

inline constexpr const char* kMeasuredPasses[] = {"shadow", "main", "motion-blur", "display"};

// Every timed frame's figures, in the order rendered (milliseconds).
struct FrameTimes {
    std::vector<double> main, gpuTotal, wall;
};

struct Measurement {
    Spread pass[std::size(kMeasuredPasses)]; // in kMeasuredPasses order (0 when it did not run)
    Spread gpuTotal;                         // per-frame sum of the passes
    Spread wall;                             // milliseconds from render() to glFinish()
    double heapAllocationsPerFrame = -1.0;   // inside render(), timed frames; -1: not counted
    FrameStats lastFrame;
    FrameTimes frames; // what the spreads above summarise

    const Spread& passTime(const std::string& name) const;
};

// Leaves the scene updated to the last measured frame.
Measurement measureFrames(Renderer& renderer, Scene& scene, const CameraSource& camera,
                          const RenderSettings& settings, const MeasureOptions& options);

// One side of a paired measurement. Each side needs its own Renderer (a renderer holds the GPU
// copy of one scene at a time).
struct MeasuredSetup {
    Renderer& renderer;
    Scene& scene;
    const CameraSource& camera;
    const RenderSettings& settings;
};

struct PairedMeasurement {
    Measurement first, second;
    // second / first per frame pair (the two frames rendered back to back), then summarised:
    // the ratio as both sides saw the same machine (pairRatios() of first.frames, second.frames).
    Spread mainRatio, gpuRatio, wallRatio;
};

// Renders the two setups' frames alternately (first then second, then second then first, so
// neither always runs on the other's warm caches), warm-up frames included.
PairedMeasurement measurePairedFrames(const MeasuredSetup& first, const MeasuredSetup& second,
                                      const MeasureOptions& options);

} // namespace penumbra
