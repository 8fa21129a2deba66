#include "QualityProbe.h"

#include "render/AccumulationReference.h"
#include "render/reference/ErrorMetrics.h"
#include "render/reference/ShadowReference.h"

#include <sstream>

namespace penumbra::bench {

namespace {

// Everything but the blur settings decides what a sub-frame looks like (the shadows and the
// specular lobes): configurations that differ only in their blur share one accumulated reference.
std::string shadingKey(const RenderSettings& s) {
    std::ostringstream key;
    const ShadowSettings& sh = s.shadows;
    key << s.width << "x" << s.height << " shadows " << sh.enabled << " " << sh.mapSize << " "
        << int(sh.pcf) << " " << sh.constantBias << " " << sh.slopeBias << " " << sh.slopeBiasUnits
        << " " << sh.normalOffset << " " << sh.poissonRadius << " " << sh.adaptivePcf << " "
        << sh.cascades << " " << sh.cascadeSplitLambda << " lobes " << s.specularLobes;
    return key.str();
}

} // namespace

struct QualityProbe::References {
    std::optional<ShadowReference> shadows;
    std::map<std::string, RgbaImageF> accumulated;
};

QualityProbe::QualityProbe(Renderer& renderer, Scene& scene, CameraSource camera, ProbeFrame frame)
    : mRenderer(renderer), mScene(scene), mCamera(std::move(camera)), mFrame(frame),
      mReferences(std::make_unique<References>()) {}

QualityProbe::~QualityProbe() = default;

RgbaImageF QualityProbe::velocity(const RenderSettings& settings) {
    const double dt = 1.0 / mFrame.fps;
    const double aspect = double(settings.width) / double(settings.height);
    mScene.resetHistory();
    mScene.update(mFrame.time - dt);
    mScene.update(mFrame.time);
    const bool shutter = settings.motionBlur.source == VelocitySource::Shutter;
    const ShutterMotion motion =
        shutter
            ? mCamera.shutterMotion(mScene, mFrame.time, dt, settings.motionBlur.shutter, aspect)
            : ShutterMotion{};
    mRenderer.render(mScene, mCamera.viewAt(mScene, mFrame.time, dt, aspect), settings,
                     shutter ? &motion : nullptr);
    return mRenderer.readVelocity();
}

Quality QualityProbe::evaluate(const RenderSettings& settings, bool withPsnr,
                               RgbaImage8* errorImage) {
    const double dt = 1.0 / mFrame.fps;
    const double aspect = double(settings.width) / double(settings.height);
    auto showFrame = [&] {
        mScene.resetHistory();
        mScene.update(mFrame.time - dt);
        mScene.update(mFrame.time);
        return mCamera.viewAt(mScene, mFrame.time, dt, aspect);
    };

    Quality quality;
    RenderSettings probed = settings;
    probed.shadowFactorOutput = true;
    probed.keepHdr = true; // readHdr() after a frame whose blur was fused into the display
    const CameraView view = showFrame();
    const bool shutter = settings.motionBlur.source == VelocitySource::Shutter;
    const ShutterMotion motion =
        shutter
            ? mCamera.shutterMotion(mScene, mFrame.time, dt, settings.motionBlur.shutter, aspect)
            : ShutterMotion{};
    mRenderer.render(mScene, view, probed, shutter ? &motion : nullptr);
    const RgbaImageF factors = mRenderer.readShadowFactors();
    const RgbaImageF image = mRenderer.readHdr();
    if (!mReferences->shadows)
        mReferences->shadows = traceShadowReference(mScene, view, settings.width, settings.height,
                                                    mRenderer.frameLights());
    const ShadowAgreement agreement = compareShadows(factors, *mReferences->shadows);
    if (agreement.comparedPixels > 0) {
        quality.misclassifiedPercent = agreement.misclassifiedPercent;
        quality.shadowRmse = agreement.rmse;
    }

    if (!withPsnr) {
        showFrame();
        return quality;
    }
    const std::string key = shadingKey(settings);
    auto reference = mReferences->accumulated.find(key);
    if (reference == mReferences->accumulated.end()) {
        const CameraAtTime cameraAt = [&](const Scene& scene, double time) {
            return mCamera.viewAt(scene, time, dt, aspect);
        };
        // The reference always has the default (most precise) depth buffer.
        RenderSettings subFrames = settings;
        subFrames.depth = DepthSettings{};
        RgbaImageF accumulated = renderAccumulationReference(
            mRenderer, mScene, cameraAt, subFrames, mFrame.time, dt, mFrame.accumulationFrames);
        reference = mReferences->accumulated.emplace(key, std::move(accumulated)).first;
    }
    quality.psnrDb = displayPsnr(image, reference->second, settings.exposure, settings.toneMapping);
    if (errorImage)
        *errorImage = displayErrorImage(image, reference->second, settings.exposure,
                                        settings.toneMapping, kErrorImageGain);
    showFrame(); // leave the scene where the caller expects it
    return quality;
}

} // namespace penumbra::bench
