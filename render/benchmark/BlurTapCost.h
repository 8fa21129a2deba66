#pragma once
// The motion blur's work on one frame, counted on the CPU from the frame's velocity image with
// the blur shader's own tap rule (shaders/common/motion_blur.glsl): a deterministic cost figure
// for choosing blur knobs where frame times are too noisy to rank configurations that differ
// by a few percent (a shared software rasteriser).

#include "render/core/RenderSettings.h"
#include "render/image/Image.h"

namespace penumbra {

struct BlurTapCost {
    double blurredPercent = 0.0;     // pixels whose blur is half a pixel or longer
    double tapsPerPixel = 0.0;       // colour taps per pixel of the frame (a still pixel: 1)
    double texelReadsPerPixel = 0.0; // the same in texel reads (a bilinear tap reads 4)
    double meanBlurPixels = 0.0;     // over the blurred pixels, after the clamp
    double maxBlurPixels = 0.0;      // the longest blur, after the clamp
};

// `velocity` is Renderer::readVelocity() (texture units per frame in .r/.g) of a frame rendered
// with `blur.source` Object or Shutter. Taps follow motion_blur.glsl: a pixel whose blur is
// len >= 0.5 pixels takes clamp(ceil(min(len, max) * tapsPerPixel) + 1, 2, samples) taps
// (`samples` when tapsPerPixel is 0), any other pixel its own texel once.
BlurTapCost countBlurTaps(const RgbaImageF& velocity, const MotionBlurSettings& blur);

} // namespace penumbra
