#pragma once
// Renders frames of a scene at given times, each one on its own: the scene's history is reset,
// updated at time - 1/fps and then at time, and the camera source gives the view at both times.
// So a frame's pixels depend only on its time, never on the frames rendered before it, which is
// what lets --frames A:B reproduce a full run byte for byte. The scene is uploaded once, when
// the SequenceRenderer is built, unless the caller hands in its own upload; the scene (and that
// upload) must outlive it.
//
//     SequenceRenderer frames(renderer, scene, CameraSource::fromPath(path), settings, 30.0);
//     RenderedFrame frame = frames.renderAt(2.0);
//     writeImage("f.png", frame.display, frame.hdr);

#include "render/Renderer.h"
#include "render/sequence/CameraSource.h"

namespace penumbra {

struct RenderedFrame {
    RgbaImage8 display;
    RgbaImageF hdr; // only read when `withHdr`
    FrameStats stats;
};

class SequenceRenderer {
public:
    SequenceRenderer(Renderer& renderer, Scene& scene, CameraSource camera, RenderSettings settings,
                     double fps);
    // With `gpuScene`, an upload of `scene` the caller keeps (a suite's cases of one scene).
    SequenceRenderer(Renderer& renderer, Scene& scene, GpuSceneHandle& gpuScene,
                     CameraSource camera, RenderSettings settings, double fps);
    // mGpuScene may refer to mOwnUpload: not copied, not moved.
    SequenceRenderer(const SequenceRenderer&) = delete;
    SequenceRenderer& operator=(const SequenceRenderer&) = delete;

    RenderedFrame renderAt(double time, bool withHdr = false);
    const RenderSettings& settings() const { return mSettings; }

private:
    Renderer& mRenderer;
    Scene& mScene;
    GpuSceneHandle mOwnUpload; // empty when the caller gave its upload
    GpuSceneHandle& mGpuScene; // mOwnUpload or the caller's
    CameraSource mCamera;
    RenderSettings mSettings;
    double mFps;
};

} // namespace penumbra
