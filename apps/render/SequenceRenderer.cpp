#include "SequenceRenderer.h"

#include <optional>

namespace penumbra {

SequenceRenderer::SequenceRenderer(Renderer& renderer, Scene& scene, CameraSource camera,
                                   RenderSettings settings, double fps)
    : mRenderer(renderer), mScene(scene), mGpuScene(renderer.upload(scene)),
      mCamera(std::move(camera)), mSettings(std::move(settings)), mFps(fps) {}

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
    mSettings.keepHdr = withHdr; // a frame that does not blur keeps its HDR image only if asked
    frame.stats = mRenderer.render(mGpuScene, mCamera.viewAt(mScene, time, dt, aspect), mSettings,
                                   motion ? &*motion : nullptr);
    frame.display = mRenderer.readDisplay();
    if (withHdr)
        frame.hdr = mRenderer.readHdr();
    return frame;
}

} // namespace penumbra
