#include "render/benchmark/FrameMeasurement.h"

#include <GL/glew.h>

#include <chrono>
#include <stdexcept>

namespace penumbra {

const Spread& Measurement::passTime(const std::string& name) const {
    for (size_t i = 0; i < std::size(kMeasuredPasses); ++i) {
        if (name == kMeasuredPasses[i])
            return pass[i];
    }
    throw std::out_of_range("Measurement: no pass '" + name + "'");
}

Measurement measureFrames(Renderer& renderer, Scene& scene, const CameraSource& camera,
                          const RenderSettings& settings, const MeasureOptions& options) {
    const double dt = 1.0 / options.fps;
    const double aspect = double(settings.width) / double(settings.height);
    std::vector<double> passTimes[std::size(kMeasuredPasses)];
    std::vector<double> totals, walls;
    // Reserved up front so that the loop itself allocates nothing between the counts.
    for (auto& times : passTimes)
        times.reserve(size_t(options.frames));
    totals.reserve(size_t(options.frames));
    walls.reserve(size_t(options.frames));
    size_t allocations = 0;

    scene.resetHistory();
    scene.update(options.startTime - (options.moving ? dt : 0.0));
    Measurement result;
    ShutterMotion motion;
    const int frameCount = options.warmupFrames + options.frames;
    for (int frame = 0; frame < frameCount; ++frame) {
        const double time = options.startTime + (options.moving ? frame * dt : 0.0);
        scene.update(time);
        const CameraView view = camera.viewAt(scene, time, options.moving ? dt : 0.0, aspect);
        if (options.redrawShadows)
            renderer.redrawShadowMaps();
        glFinish();
        const size_t allocationsBefore = options.heapAllocations ? options.heapAllocations() : 0;
        const auto start = std::chrono::steady_clock::now();
        if (settings.motionBlur.source == VelocitySource::Shutter) {
            // Evaluating the curves at the shutter's ends is part of this source's cost.
            motion = camera.shutterMotion(scene, time, options.moving ? dt : 0.0,
                                          settings.motionBlur.shutter, aspect);
            result.lastFrame = renderer.render(scene, view, settings, &motion);
        } else {
            result.lastFrame = renderer.render(scene, view, settings);
        }
        glFinish();
        const size_t allocationsAfter = options.heapAllocations ? options.heapAllocations() : 0;
        const double wallMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        if (frame < options.warmupFrames)
            continue;
        allocations += allocationsAfter - allocationsBefore;
        double total = 0.0;
        for (size_t p = 0; p < std::size(kMeasuredPasses); ++p) {
            const double ms = result.lastFrame.gpuMilliseconds(kMeasuredPasses[p]);
            passTimes[p].push_back(ms);
            total += ms;
        }
        totals.push_back(total);
        walls.push_back(wallMs);
    }
    for (size_t p = 0; p < std::size(kMeasuredPasses); ++p)
        result.pass[p] = summarize(passTimes[p]);
    result.gpuTotal = summarize(totals);
    result.wall = summarize(walls);
    if (options.heapAllocations && options.frames > 0)
        result.heapAllocationsPerFrame = double(allocations) / double(options.frames);
    return result;
}

} // namespace penumbra
