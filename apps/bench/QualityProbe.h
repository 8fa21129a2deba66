#pragma once
// Error of a configuration against the ground truth at one frame (docs/references.md):
// shadows against Embree ray casting (misclassified pixels, RMSE of the shadow factor), the
// blurred image against the accumulation of sub-frames across the shutter (PSNR, display-
// referred). References are computed once per scene and per shading state, then cached.

#include "render/Renderer.h"
#include "render/sequence/CameraSource.h"

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <string>

namespace penumbra::bench {

struct Quality {
    static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
    double misclassifiedPercent = kNone;
    double shadowRmse = kNone;
    double psnrDb = kNone; // +inf prints as "inf"
};

struct ProbeFrame {
    double time = 0.0; // the frame evaluated
    double fps = 30.0;
    int accumulationFrames = 64; // K sub-frames of the shutter reference
};

class QualityProbe {
public:
    QualityProbe(Renderer& renderer, Scene& scene, CameraSource camera, ProbeFrame frame);
    ~QualityProbe();

    // Renders the frame with `settings` (plus the shadow-factor output) and compares; the PSNR
    // only when `withPsnr` (it may cost an accumulated reference). With `errorImage`, the PSNR's
    // per-pixel error goes there too (displayErrorImage() at kErrorImageGain; left empty when
    // no PSNR is measured).
    Quality evaluate(const RenderSettings& settings, bool withPsnr = true,
                     RgbaImage8* errorImage = nullptr);
    static constexpr float kErrorImageGain = 8.0f; // white: 1/8 of the display range or more

    // The evaluated frame's velocities (Renderer::readVelocity()) rendered with `settings`.
    RgbaImageF velocity(const RenderSettings& settings);

private:
    struct References;
    Renderer& mRenderer;
    Scene& mScene;
    CameraSource mCamera;
    ProbeFrame mFrame;
    std::unique_ptr<References> mReferences;
};

} // namespace penumbra::bench
