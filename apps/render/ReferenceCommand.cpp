#include "ReferenceCommand.h"

#include "render/AccumulationReference.h"
#include "render/Renderer.h"
#include "render/image/ImageIo.h"
#include "render/reference/ErrorMetrics.h"
#include "render/reference/ShadowReference.h"

#include <chrono>
#include <cstdio>
#include <optional>

namespace penumbra {

void addReferenceOptions(CLI::App& app, ReferenceOptions& options) {
    app.add_flag("--reference", options.report,
                 "print the frame's error against the references: shadow misclassification % "
                 "and RMSE (Embree ray casting), PSNR against the accumulated motion blur");
    app.add_option("--accumulate", options.subFrames,
                   "sub-frames K of the accumulated motion-blur reference")
        ->capture_default_str()
        ->check(CLI::Range(1, 4096));
    app.add_option("--reference-rays", options.raysPerAxis,
                   "primary rays per pixel and axis of the shadow reference (n*n rays)")
        ->capture_default_str()
        ->check(CLI::Range(1, 16));
    app.add_option("--accumulated-output", options.accumulated,
                   "also write the accumulated reference image (.exr or .png)");
}

namespace {
double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
} // namespace

int runReferenceReport(Scene& scene, const CameraSource& camera, bool stillCamera, double time,
                       double fps, const RenderSettings& settings, const std::string& shaderDir,
                       const ReferenceOptions& options) {
    const double dt = 1.0 / fps;
    const double aspect = double(settings.width) / settings.height;
    scene.resetHistory();
    scene.update(time - dt);
    scene.update(time);
    const CameraView view = camera.viewAt(scene, time, dt, aspect);
    std::optional<ShutterMotion> motion;
    if (settings.motionBlur.source == VelocitySource::Shutter)
        motion = camera.shutterMotion(scene, time, dt, settings.motionBlur.shutter, aspect);

    Renderer renderer(shaderDir);
    RenderSettings measured = settings;
    measured.shadowFactorOutput = true;
    measured.keepHdr = true; // the report reads the HDR images
    {
        // Freed at the brace, before renderAccumulationReference() uploads the scene again.
        GpuSceneHandle gpuScene = renderer.upload(scene);
        renderer.render(gpuScene, view, measured, motion ? &*motion : nullptr);
    }
    const RgbaImageF final = renderer.readHdr();
    const RgbaImageF unblurred = renderer.readUnblurredHdr();
    const RgbaImageF factors = renderer.readShadowFactors();
    const std::vector<PhongLight> lights = renderer.frameLights();

    auto start = std::chrono::steady_clock::now();
    const ShadowReference shadows =
        traceShadowReference(scene, view, settings.width, settings.height, lights,
                             {.samplesPerAxis = options.raysPerAxis});
    std::printf("shadow reference: %zu primary, %zu shadow rays (Embree), %.2f s\n",
                shadows.primaryRays, shadows.shadowRays, secondsSince(start));
    const size_t compared = std::min<size_t>(lights.size(), 4);
    for (size_t l = 0; l < compared; ++l) {
        const ShadowAgreement a = compareShadows(factors, shadows, int(l));
        std::printf("shadow light %zu: %zu px compared, misclassified %.3f %%, RMSE %.4f\n", l,
                    a.comparedPixels, a.misclassifiedPercent, a.rmse);
    }
    if (compared > 0) {
        const ShadowAgreement all = compareShadows(factors, shadows);
        std::printf("shadow all lights: %zu px compared, misclassified %.3f %%, RMSE %.4f\n",
                    all.comparedPixels, all.misclassifiedPercent, all.rmse);
    }

    start = std::chrono::steady_clock::now();
    const CameraAtTime cameraAt = [&](const Scene& s, double t) {
        return stillCamera ? view : camera.viewAt(s, t, dt, aspect);
    };
    const RgbaImageF truth = renderAccumulationReference(renderer, scene, cameraAt, settings, time,
                                                         dt, options.subFrames);
    std::printf("accumulated reference: %d sub-frames over [%.6f, %.6f] s, %.2f s\n",
                options.subFrames, time - 0.5 * settings.motionBlur.shutter * dt,
                time + 0.5 * settings.motionBlur.shutter * dt, secondsSince(start));
    std::printf("PSNR final (%s): display %.2f dB, linear %.2f dB\n",
                settings.motionBlur.enabled ? "blurred" : "unblurred",
                displayPsnr(final, truth, settings.exposure, settings.toneMapping),
                linearPsnr(final, truth, settings.exposure));
    std::printf("PSNR unblurred: display %.2f dB, linear %.2f dB\n",
                displayPsnr(unblurred, truth, settings.exposure, settings.toneMapping),
                linearPsnr(unblurred, truth, settings.exposure));
    if (!options.accumulated.empty()) {
        const RgbaImage8 display = displayImage(truth, settings.exposure, settings.toneMapping);
        if (std::string error = writeImage(options.accumulated, display, truth); !error.empty()) {
            std::fprintf(stderr, "error: %s\n", error.c_str());
            return 1;
        }
    }
    return 0;
}

} // namespace penumbra
