#pragma once
// How far an image or a shadow-factor image is from its reference (docs/references.md defines
// each figure). GL-free: it works on read-back images.

#include "render/core/RenderSettings.h"
#include "render/image/Image.h"
#include "render/reference/ShadowReference.h"

#include <cstddef>

namespace penumbra {

struct ShadowAgreement {
    // Pixels compared: geometry in both images and the reference's N.L > 0, summed over lights.
    size_t comparedPixels = 0;
    // Compared pixels where the renderer's factor < 0.5 and the reference is lit (>= 0.5), or the
    // reverse.
    size_t misclassifiedPixels = 0;
    double misclassifiedPercent = 0.0; // 100 * misclassified / compared (0 when none compared)
    double rmse = 0.0; // sqrt(mean((factor - reference visibility)^2)) over the compared pixels
    // Pixels with geometry in one image only (silhouettes that differ), not compared.
    size_t coverageMismatches = 0;
};

// `factors` as Renderer::readShadowFactors() gives them: channel l holds light l's factor
// (1 lit, 0 shadowed), -1 where the pixel shows no geometry. light = -1: lights
// 0..min(4, lightCount)-1 together; 0..3: that light alone.
ShadowAgreement compareShadows(const RgbaImageF& factors, const ShadowReference& reference,
                               int light = -1);

// The display transform of shaders/display.frag on the CPU: exposure, tone mapping, sRGB
// encoding, clamped to [0, 1].
glm::vec3 displayEncode(glm::vec3 linear, float exposure, ToneMapping toneMapping);
// displayEncode() over a whole linear image, rounded to 8 bits, alpha 255: what the display pass
// would write for it (an accumulated reference as a PNG, or to compare with one).
RgbaImage8 displayImage(const RgbaImageF& linear, float exposure, ToneMapping toneMapping);

// PSNR in dB over RGB: 10 log10(1 / MSE), MSE the mean over pixels and the three channels of
// the squared difference of the display-referred values (displayEncode). Identical images give
// +infinity. Throws std::invalid_argument when the sizes differ.
double displayPsnr(const RgbaImageF& image, const RgbaImageF& reference, float exposure,
                   ToneMapping toneMapping);
// The same on linear HDR values clamped to [0, 1] (exposure applied first).
double linearPsnr(const RgbaImageF& image, const RgbaImageF& reference, float exposure = 1.0f);

// Where displayPsnr()'s error lies: each pixel's RMS over RGB of the display-referred
// difference, times `gain`, as grey (255 = an error of 1 / gain or more), alpha 255. Throws
// std::invalid_argument when the sizes differ.
RgbaImage8 displayErrorImage(const RgbaImageF& image, const RgbaImageF& reference, float exposure,
                             ToneMapping toneMapping, float gain);

} // namespace penumbra
