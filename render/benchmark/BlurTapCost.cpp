#include "render/benchmark/BlurTapCost.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

BlurTapCost countBlurTaps(const RgbaImageF& velocity, const MotionBlurSettings& blur) {
    BlurTapCost cost;
    const size_t pixels = size_t(velocity.width) * size_t(velocity.height);
    if (pixels == 0)
        return cost;
    const int readsPerTap = blur.bilinearTaps ? 4 : 1;
    double taps = 0.0, reads = 0.0, blurLength = 0.0;
    size_t blurred = 0;
    for (size_t i = 0; i < pixels; ++i) {
        // The shader's expression, in float as it computes it.
        const float x = velocity.pixels[4 * i] * blur.shutter * float(velocity.width);
        const float y = velocity.pixels[4 * i + 1] * blur.shutter * float(velocity.height);
        const float len = std::sqrt(x * x + y * y);
        if (!(len >= 0.5f) || std::isinf(len) || blur.samples <= 1) {
            taps += 1.0; // texelFetch of the centre
            reads += 1.0;
            continue;
        }
        const float clamped = std::min(len, blur.maxBlurPixels);
        int samples = blur.samples;
        if (blur.tapsPerPixel > 0.0f)
            samples = std::clamp(int(std::ceil(clamped * blur.tapsPerPixel)) + 1, 2, blur.samples);
        // The centre's texelFetch plus the taps along the blur.
        taps += 1.0 + samples;
        reads += 1.0 + double(samples) * readsPerTap;
        blurLength += clamped;
        cost.maxBlurPixels = std::max(cost.maxBlurPixels, double(clamped));
        ++blurred;
    }
    cost.blurredPercent = 100.0 * double(blurred) / double(pixels);
    cost.tapsPerPixel = taps / double(pixels);
    cost.texelReadsPerPixel = reads / double(pixels);
    cost.meanBlurPixels = blurred ? blurLength / double(blurred) : 0.0;
    return cost;
}

} // namespace penumbra
