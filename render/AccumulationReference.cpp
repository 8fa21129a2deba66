#include "render/AccumulationReference.h"

#include "render/Renderer.h"
#include "render/core/ShutterMotion.h"

#include <stdexcept>
#include <string>

namespace penumbra {

RgbaImageF renderAccumulationReference(Renderer& renderer, Scene& scene,
                                       const CameraAtTime& cameraAt, const RenderSettings& settings,
                                       double time, double frameInterval, int subFrames) {
    if (subFrames < 1 || !(frameInterval > 0.0))
        throw std::invalid_argument("renderAccumulationReference(): " + std::to_string(subFrames) +
                                    " sub-frames over a frame of " + std::to_string(frameInterval) +
                                    " s (need >= 1 and > 0)");
    RenderSettings still = settings;
    still.motionBlur.enabled = false;
    still.keepHdr = true; // each sub-frame's HDR colour is summed
    const ShutterInterval shutter =
        ShutterInterval::centred(time, frameInterval, settings.motionBlur.shutter);
    std::vector<double> sum;
    RgbaImageF out;
    for (int i = 0; i < subFrames; ++i) {
        const double t = shutter.open + (i + 0.5) * (shutter.close - shutter.open) / subFrames;
        scene.resetHistory(); // no blur, so no history: each sub-frame is its own still
        scene.update(t);
        renderer.render(scene, cameraAt(scene, t), still);
        const RgbaImageF frame = renderer.readUnblurredHdr();
        if (sum.empty()) {
            sum.assign(frame.pixels.size(), 0.0);
            out.width = frame.width;
            out.height = frame.height;
        }
        for (size_t k = 0; k < sum.size(); ++k)
            sum[k] += frame.pixels[k];
    }
    out.pixels.resize(sum.size());
    for (size_t k = 0; k < sum.size(); ++k)
        out.pixels[k] = float(sum[k] / subFrames);
    scene.resetHistory();
    scene.update(time - frameInterval);
    scene.update(time);
    return out;
}

} // namespace penumbra
