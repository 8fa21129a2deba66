#pragma once
// Runs a frame: shadow pass -> forward Phong pass (HDR colour + velocity) -> motion blur ->
// display (tone map, sRGB). A frame that does not blur (and has no blended draws) skips the HDR
// targets: its main pass tone maps straight into the display image (RenderSettings::keepHdr). Needs
// a current OpenGL 4.5 core context with loaded entry points (render/platform) for its whole life.
//
//     Renderer renderer;
//     GpuSceneHandle gpuScene = renderer.upload(scene); // meshes, textures, materials
//     scene.update(t - 1.0 / fps);
//     scene.update(t);
//     settings.keepHdr = true; // readHdr() below, whether or not the frame blurs
//     FrameStats stats = renderer.render(gpuScene, CameraView::fromNode(scene, camera), settings);
//     writeImage("out.exr", renderer.readDisplay(), renderer.readHdr());

#include "render/FrameTimer.h"
#include "render/GpuSceneHandle.h"
#include "render/RenderTargets.h"
#include "render/core/CameraView.h"
#include "render/core/FrameContext.h"
#include "render/core/LightClusters.h"
#include "render/core/LightTable.h"
#include "render/core/RenderSettings.h"
#include "render/core/ShutterMotion.h"
#include "render/gl/ShaderLibrary.h"
#include "render/image/Image.h"

#include "scenegraph/PhongMapping.h"

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

class GpuScene;
struct DrawList;
class DeformationBuffers;
class ShadowPass;
class ForwardPhongPass;
class MotionBlurPass;
class DisplayPass;

struct FrameStats {
    // "shadow", "main", "motion-blur", "display" (the passes that ran). A blur gathered inside
    // the display pass (MotionBlurSettings::fuseWithDisplay) is timed as part of "display".
    PassTimes gpuTimes;
    size_t drawCount = 0;
    size_t lightCount = 0;
    size_t shadowMaps = 0; // 2D maps plus cube maps in use (rendered or reused)
    // Casters past the texture slots or shadows.maxPointShadows (lit unshadowed).
    size_t droppedShadowLights = 0;
    size_t skippedPrimitives = 0; // primitives without vertices, not drawn

    // The work done (docs/rendering.md, "Work skipping"). A pass counts once per run; the
    // shadow pass once per depth render (a 2D map, or one face of a cube map).
    struct Passes {
        size_t shadow = 0, main = 0, blur = 0, display = 0;
    } passes;
    size_t shadowDraws = 0, mainDraws = 0; // draw calls per pass
    size_t outOfView = 0;                  // items the main pass culled (view frustum)
    bool clusteredLights = false;          // the main pass looped over clustered light lists
    size_t instancesDrawn = 0;             // main pass: mainDraws with every instance counted
    size_t shadowMapsRendered = 0;         // maps drawn this frame (a cube map counts once)
    size_t shadowMapsReused = 0;           // maps kept from an earlier frame unchanged
    size_t culledShadowLights = 0;         // casting lights that light nothing visible
    size_t programSwitches = 0;            // glUseProgram calls over all passes
    bool blurRan = false;                  // false: motion blur off, or no pixel moved
    size_t targetBytes = 0;                // GPU memory of the frame's render targets
    size_t shadowMapBytes = 0;             // GPU memory of the shadow maps allocated

    double gpuMilliseconds(std::string_view pass) const;
};

class Renderer {
public:
    // Shaders from `shaderFolder` (empty: ShaderLibrary::defaultFolder()).
    explicit Renderer(std::filesystem::path shaderFolder = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // The GPU copy of `scene` (GpuSceneHandle.h). Upload again after changing the scene's
    // geometry or images; node transforms, morph weights, lights and cameras are read from the
    // Scene every frame.
    [[nodiscard]] GpuSceneHandle upload(const Scene& scene);

    // Renders a frame of the handle's scene. Throws std::invalid_argument for settings out of
    // range or an empty handle, std::logic_error when the handle's Scene was replaced since
    // the upload, and ShaderError when a shader does not build. A handle other than the last
    // frame's renders every shadow map anew. With `motion` (the velocity source `shutter`):
    // velocities from its open and close matrices instead of previous/current (the raster
    // itself stays at the scene's current matrices); std::invalid_argument when settings ask
    // for `shutter` without a motion or the motion does not hold a matrix per node. The
    // handle is not const: the frame creates textures in the upload on their first use and
    // sets its samplers' anisotropy.
    FrameStats render(GpuSceneHandle& gpuScene, const CameraView& camera,
                      const RenderSettings& settings, const ShutterMotion* motion = nullptr);

    // The same from a Scene (for tests and short programs): the renderer keeps one upload,
    // keyed by the Scene's identity() (a new Scene, even at a freed one's address, uploads
    // anew); call forgetScene() after changing that scene's geometry or images.
    FrameStats render(const Scene& scene, const CameraView& camera, const RenderSettings& settings);
    FrameStats render(const Scene& scene, const CameraView& camera, const RenderSettings& settings,
                      const ShutterMotion* motion);
    // The same from a camera node (its camera and its world matrices now and one frame ago).
    FrameStats render(const Scene& scene, NodeId cameraNode, const RenderSettings& settings) {
        return render(scene, CameraView::fromNode(scene, cameraNode), settings);
    }
    // Drops the upload the Scene overloads keep.
    void forgetScene();
    // The next frame renders every shadow map again, as if its casters had moved (benchmarks
    // that measure the shadow pass of a scene standing still).
    void redrawShadowMaps();

    // The last frame's images (rows top to bottom).
    RgbaImage8 readDisplay() const;
    // After motion blur (what EXR files get). These three throw std::logic_error after a frame
    // rendered straight to the display (lastFrameHasHdr() false: it did not blur and
    // RenderSettings::keepHdr was off); readHdr() also after a frame whose blur went straight
    // into the display (MotionBlurSettings::fuseWithDisplay) without keepHdr.
    RgbaImageF readHdr() const;
    RgbaImageF readUnblurredHdr() const; // the main pass's colour
    RgbaImageF readVelocity() const;     // .r/.g: texture units per frame
    bool lastFrameHasHdr() const { return !mLastFrameDirect; }
    // The framebuffer holding the last frame's display image (colour attachment 0, GL's rows
    // bottom up) and its size, for a viewer to blit it to a window without a CPU round trip.
    GLuint displayFramebuffer() const { return mTargets.displayFramebuffer.id(); }
    glm::ivec2 displaySize() const { return {mTargets.width(), mTargets.height()}; }
    // Lights 0..3's shadow factors (.r = light 0 ...; 1 lit, 0 shadowed, -1 no geometry) of a
    // frame rendered with settings.shadowFactorOutput; throws std::logic_error otherwise.
    RgbaImageF readShadowFactors() const;
    // The last frame's lights in world space, in shader order (render/core/LightTable.h), as
    // readShadowFactors() uses it (the default light included when the scene has none).
    const std::vector<PhongLight>& frameLights() const { return mLightTable.frameLights(); }

    ShaderLibrary& shaders() { return mShaders; }

private:
    // The steps of render(), in order; each reads what the ones before left in the members.
    void gatherLights(const Scene& scene, const CameraView& camera, const RenderSettings& settings);
    bool anyShadowCaster(const Scene& scene, const RenderSettings& settings) const;
    bool clusterLights(const FrameContext& frame, const RenderSettings& settings);
    // Whether the frame blurs and whether its main pass writes the display image directly.
    void chooseFramePath(const FrameContext& frame, const RenderSettings& settings,
                         bool shutterVelocity);
    void blurAndDisplay(const FrameContext& frame, const RenderSettings& settings,
                        FrameStats& stats);
    void requireHdr(const char* function) const;

    ShaderLibrary mShaders;
    RenderTargets mTargets;
    FrameTimer mTimer;
    GpuSceneHandle mSceneUpload;   // the Scene overloads' upload
    uint64_t mLastSceneSerial = 0; // the handle of the last frame (shadow map reuse)
    std::unique_ptr<ShadowPass> mShadowPass;
    std::unique_ptr<ForwardPhongPass> mForwardPass;
    std::unique_ptr<MotionBlurPass> mMotionBlurPass;
    std::unique_ptr<DisplayPass> mDisplayPass;
    bool mLastFrameBlurred = false;
    bool mLastFrameDirect = false;   // main pass straight into the display target
    bool mBlurredColorReady = false; // mTargets.blurredColor holds the last frame's blur
    // Per-frame storage, kept for its capacity: a steady frame allocates nothing.
    std::unique_ptr<DrawList> mDraws;
    std::unique_ptr<DeformationBuffers> mDeformation;
    LightTable mLightTable;
    LightClusters mClusters;
};

} // namespace penumbra
