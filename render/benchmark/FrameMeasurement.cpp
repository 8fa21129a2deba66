#include "render/benchmark/FrameMeasurement.h"

#include <GL/glew.h>

#include <chrono>
#include <stdexcept>
#include <string_view>

namespace penumbra {

const Spread& Measurement::passTime(const std::string& name) const {
    for (size_t i = 0; i < std::size(kMeasuredPasses); ++i) {
        if (name == kMeasuredPasses[i])
            return pass[i];
    }
    throw std::out_of_range("Measurement: no pass '" + name + "'");
}

namespace {

constexpr size_t kMainPass = 1; // "main" in kMeasuredPasses
static_assert(std::string_view(kMeasuredPasses[kMainPass]) == "main");

// Renders and times the frames of one setup, one at a time, keeping every timed frame's figures
// until summarize().
class FrameRecorder {
public:
    FrameRecorder(const MeasuredSetup& setup, const MeasureOptions& options)
        : mSetup(setup), mOptions(options), mDt(1.0 / options.fps),
          mAspect(double(setup.settings.width) / double(setup.settings.height)) {
        // Reserved up front so that the loop itself allocates nothing between the counts.
        for (auto& times : mPassTimes)
            times.reserve(size_t(options.frames));
        mTotals.reserve(size_t(options.frames));
        mWalls.reserve(size_t(options.frames));
        setup.scene.resetHistory();
        setup.scene.update(options.startTime - (options.moving ? mDt : 0.0));
    }

    // Frame `frame` of warmupFrames + frames; the warm-up frames are rendered, not recorded.
    void renderFrame(int frame) {
        const double time = mOptions.startTime + (mOptions.moving ? frame * mDt : 0.0);
        Scene& scene = mSetup.scene;
        scene.update(time);
        const CameraView view =
            mSetup.camera.viewAt(scene, time, mOptions.moving ? mDt : 0.0, mAspect);
        if (mOptions.redrawShadows)
            mSetup.renderer.redrawShadowMaps();
        glFinish();
        const size_t allocationsBefore = mOptions.heapAllocations ? mOptions.heapAllocations() : 0;
        const auto start = std::chrono::steady_clock::now();
        if (mSetup.settings.motionBlur.source == VelocitySource::Shutter) {
            // Evaluating the curves at the shutter's ends is part of this source's cost.
            mMotion = mSetup.camera.shutterMotion(scene, time, mOptions.moving ? mDt : 0.0,
                                                  mSetup.settings.motionBlur.shutter, mAspect);
            mResult.lastFrame = mSetup.renderer.render(scene, view, mSetup.settings, &mMotion);
        } else {
            mResult.lastFrame = mSetup.renderer.render(scene, view, mSetup.settings);
        }
        glFinish();
        const size_t allocationsAfter = mOptions.heapAllocations ? mOptions.heapAllocations() : 0;
        const double wallMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        if (frame < mOptions.warmupFrames)
            return;
        mAllocations += allocationsAfter - allocationsBefore;
        double total = 0.0;
        for (size_t p = 0; p < std::size(kMeasuredPasses); ++p) {
            const double ms = mResult.lastFrame.gpuMilliseconds(kMeasuredPasses[p]);
            mPassTimes[p].push_back(ms);
            total += ms;
        }
        mTotals.push_back(total);
        mWalls.push_back(wallMs);
    }

    Measurement summarize() const {
        Measurement result = mResult;
        for (size_t p = 0; p < std::size(kMeasuredPasses); ++p)
            result.pass[p] = penumbra::summarize(mPassTimes[p]);
        result.gpuTotal = penumbra::summarize(mTotals);
        result.wall = penumbra::summarize(mWalls);
        result.frames = {mPassTimes[kMainPass], mTotals, mWalls};
        if (mOptions.heapAllocations && mOptions.frames > 0)
            result.heapAllocationsPerFrame = double(mAllocations) / double(mOptions.frames);
        return result;
    }

    const std::vector<double>& passTimes(const char* pass) const {
        for (size_t p = 0; p < std::size(kMeasuredPasses); ++p) {
            if (std::string_view(pass) == kMeasuredPasses[p])
                return mPassTimes[p];
        }
        throw std::out_of_range(std::string("FrameRecorder: no pass '") + pass + "'");
    }
    const std::vector<double>& totals() const { return mTotals; }
    const std::vector<double>& walls() const { return mWalls; }

private:
    const MeasuredSetup& mSetup;
    const MeasureOptions& mOptions;
    const double mDt, mAspect;
    std::vector<double> mPassTimes[std::size(kMeasuredPasses)];
    std::vector<double> mTotals, mWalls;
    size_t mAllocations = 0;
    ShutterMotion mMotion;
    Measurement mResult;
};

} // namespace

Measurement measureFrames(Renderer& renderer, Scene& scene, const CameraSource& camera,
                          const RenderSettings& settings, const MeasureOptions& options) {
    const MeasuredSetup setup{renderer, scene, camera, settings};
    FrameRecorder recorder(setup, options);
    for (int frame = 0; frame < options.warmupFrames + options.frames; ++frame)
        recorder.renderFrame(frame);
    return recorder.summarize();
}

PairedMeasurement measurePairedFrames(const MeasuredSetup& first, const MeasuredSetup& second,
                                      const MeasureOptions& options) {
    if (&first.renderer == &second.renderer)
        throw std::invalid_argument("measurePairedFrames(): the two setups share one Renderer; "
                                    "give each its own (a renderer holds one scene's GPU copy)");
    FrameRecorder a(first, options), b(second, options);
    for (int frame = 0; frame < options.warmupFrames + options.frames; ++frame) {
        FrameRecorder& before = frame % 2 == 0 ? a : b;
        FrameRecorder& after = frame % 2 == 0 ? b : a;
        before.renderFrame(frame);
        after.renderFrame(frame);
    }
    PairedMeasurement result;
    result.first = a.summarize();
    result.second = b.summarize();
    result.mainRatio = pairRatios(a.passTimes("main"), b.passTimes("main"));
    result.gpuRatio = pairRatios(a.totals(), b.totals());
    result.wallRatio = pairRatios(a.walls(), b.walls());
    return result;
}

} // namespace penumbra
