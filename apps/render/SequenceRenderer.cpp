#include "SequenceRenderer.h"

#include <optional>
#include <stdexcept>

namespace penumbra {

SequenceRenderer::SequenceRenderer(Renderer& renderer, Scene& scene, CameraSource camera,
                                   RenderSettings settings, double fps)
    : mRenderer(renderer), mScene(scene), mOwnUpload(renderer.upload(scene)), mGpuScene(mOwnUpload),
      mCamera(std::move(camera)), mSettings(std::move(settings)), mFps(fps) {}

SequenceRenderer::SequenceRenderer(Renderer& renderer, Scene& scene, GpuSceneHandle& gpuScene,
                                   CameraSource camera, RenderSettings settings, double fps)
    : mRenderer(renderer), mScene(scene), mGpuScene(gpuScene), mCamera(std::move(camera)),
      mSettings(std::move(settings)), mFps(fps) {
    if (gpuScene.empty() || &gpuScene.scene() != &scene)
        throw std::invalid_argument("SequenceRenderer: the GPU scene handle is not an upload of "
                                    "the scene it is given with");
}

RenderedFrame SequenceRenderer::renderAt(double time, bool withHdr) {
    const double dt = 1.0 / mFps;
    mScene.resetHistory();
    mScene.update(time - dt);
    mScene.update(time);
    const double aspect = double(mSettings.width) / mSettings.height;
    RenderedFrame frame;
    std::optional<ShutterMotion> motion;
    if (mSettings.motionBlur.source == VelocitySource::Shutter)
        motion = mCamera.shutterMotion(mScene, time, dt, mSettings.motionBlur.shutter, aspect);
    // A frame that does not blur, or blurs inside the display pass, keeps its HDR image only if
    // asked.
    mSettings.keepHdr = withHdr;
    frame.stats = mRenderer.render(mGpuScene, mCamera.viewAt(mScene, time, dt, aspect), mSettings,
                                   motion ? &*motion : nullptr);
    frame.display = mRenderer.readDisplay();
    if (withHdr)
        frame.hdr = mRenderer.readHdr();
    return frame;
}

} // namespace penumbra
