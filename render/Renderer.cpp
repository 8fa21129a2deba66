#include "render/Renderer.h"

#include "render/DeformationBuffers.h"
#include "render/DrawList.h"
#include "render/GpuScene.h"
#include "render/core/DefaultLight.h"
#include "render/passes/DisplayPass.h"
#include "render/passes/ForwardPhongPass.h"
#include "render/passes/MotionBlurPass.h"
#include "render/passes/ShadowPass.h"

#include "scenegraph/PhongMapping.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace penumbra {

namespace {

RgbaImageF readFloat(const GlTexture& texture, int width, int height) {
    RgbaImageF image;
    image.width = width;
    image.height = height;
    image.pixels.resize(size_t(width) * height * 4);
    glGetTextureImage(texture.id(), 0, GL_RGBA, GL_FLOAT,
                      GLsizei(image.pixels.size() * sizeof(float)), image.pixels.data());
    flipRows(image);
    return image;
}

} // namespace

double FrameStats::gpuMilliseconds(std::string_view pass) const {
    for (const auto& time : gpuTimes) {
        if (pass == time.pass)
            return time.milliseconds;
    }
    return 0.0;
}

Renderer::Renderer(std::filesystem::path shaderFolder)
    : mShaders(std::move(shaderFolder)), mShadowPass(std::make_unique<ShadowPass>(mShaders)),
      mForwardPass(std::make_unique<ForwardPhongPass>(mShaders)),
      mMotionBlurPass(std::make_unique<MotionBlurPass>(mShaders)),
      mDisplayPass(std::make_unique<DisplayPass>(mShaders)), mDraws(std::make_unique<DrawList>()),
      mDeformation(std::make_unique<DeformationBuffers>()) {}

Renderer::~Renderer() {
    // glDeleteProgram only flags the program that is still current; unbind it so every
    // program really goes when the members are destroyed (the GL object census test counts).
    glUseProgram(0);
}

GpuSceneHandle Renderer::upload(const Scene& scene) {
    return GpuSceneHandle(std::make_unique<GpuScene>(scene), scene.identity());
}

void Renderer::forgetScene() {
    mShadowPass->invalidate();
    mDraws->items.clear(); // it points into the GpuScene
    mSceneUpload = GpuSceneHandle();
}

void Renderer::redrawShadowMaps() {
    mShadowPass->invalidate();
}

namespace {

// What render() refuses before touching GL: settings out of range, a shutter motion that is
// missing or does not cover the scene.
void checkRenderArguments(const Scene& scene, const RenderSettings& settings,
                          const ShutterMotion* motion, bool shutterVelocity) {
    if (std::string error = settings.validate(); !error.empty())
        throw std::invalid_argument("Renderer::render(): " + error);
    if (shutterVelocity && !motion)
        throw std::invalid_argument("Renderer::render(): the velocity source 'shutter' needs the "
                                    "shutter motion (render(..., const ShutterMotion*))");
    if (shutterVelocity && (motion->openWorld.size() < scene.nodeCount() ||
                            motion->closeWorld.size() < scene.nodeCount()))
        throw std::invalid_argument("Renderer::render(): the shutter motion holds " +
                                    std::to_string(motion->openWorld.size()) + "/" +
                                    std::to_string(motion->closeWorld.size()) +
                                    " node matrices, the scene has " +
                                    std::to_string(scene.nodeCount()) + " nodes");
}

void addShadowStats(const ShadowPass::Outputs& shadows, FrameStats& stats) {
    stats.shadowMaps = shadows.maps2D.size() + shadows.cubeCount();
    stats.droppedShadowLights = shadows.droppedLights;
    stats.culledShadowLights = shadows.culledLights;
    stats.passes.shadow = shadows.depthRenders;
    stats.shadowDraws = shadows.draws;
    stats.shadowMapsRendered = shadows.mapsRendered;
    stats.shadowMapsReused = shadows.mapsReused;
    stats.programSwitches = shadows.programSwitches;
}

// The shadow pass's slots, handed to the light table (which is GL-free, so it does not know
// ShadowPass::Outputs).
void copyShadows(const ShadowPass::Outputs& shadows, LightTable& table) {
    for (size_t i = 0; i < table.size(); ++i)
        table.setShadow(i, shadows.shadows[i]);
}

bool usesShutterVelocity(const RenderSettings& settings) {
    return settings.motionBlur.source == VelocitySource::Shutter && settings.motionBlur.enabled;
}

} // namespace

FrameStats Renderer::render(const Scene& scene, const CameraView& camera,
                            const RenderSettings& settings) {
    return render(scene, camera, settings, nullptr);
}

FrameStats Renderer::render(const Scene& scene, const CameraView& camera,
                            const RenderSettings& settings, const ShutterMotion* motion) {
    // By identity, not address: a Scene built where a freed one lived is a new scene.
    if (mSceneUpload.empty() || mSceneUpload.sceneIdentity() != scene.identity()) {
        // Refuse bad arguments before the upload, as the handle overload does before GL.
        checkRenderArguments(scene, settings, motion, usesShutterVelocity(settings));
        mDraws->items.clear();           // it points into the GpuScene
        mSceneUpload = GpuSceneHandle(); // the old copy goes before the new one is built
        mSceneUpload = upload(scene);
    }
    return render(mSceneUpload, camera, settings, motion);
}

FrameStats Renderer::render(GpuSceneHandle& gpuScene, const CameraView& camera,
                            const RenderSettings& settings, const ShutterMotion* motion) {
    if (gpuScene.empty())
        throw std::invalid_argument("Renderer::render(): the GPU scene handle is empty "
                                    "(default-built or moved from); pass one from upload()");
    const Scene& scene = gpuScene.scene();
    if (scene.identity() != gpuScene.sceneIdentity())
        throw std::logic_error("Renderer::render(): the handle's Scene was replaced since its "
                               "upload (identity " +
                               std::to_string(gpuScene.sceneIdentity()) + " then, " +
                               std::to_string(scene.identity()) + " now); upload it again");
    const bool shutterVelocity = usesShutterVelocity(settings);
    checkRenderArguments(scene, settings, motion, shutterVelocity);
    if (gpuScene.serial() != mLastSceneSerial) {
        // Kept maps hold another upload's casters (whose primitives may even share addresses
        // with this one's).
        mShadowPass->invalidate();
        mLastSceneSerial = gpuScene.serial();
    }
    GpuScene& gpu = gpuScene.gpuScene();
    gpu.setMaxAnisotropy(settings.textureAnisotropy);
    gpu.syncMaterials();
    mTimer.setEnabled(settings.gpuTimers);
    const bool skip = settings.skipUnneededWork;

    const FrameContext frame =
        makeFrame(scene, camera, settings.width, settings.height, settings.depth.reversedZ);
    DrawList& draws = *mDraws;
    draws.rebuild(gpu, frame, settings.frustumCulling);
    mDeformation->update(scene, draws, shutterVelocity ? motion : nullptr);
    const DeformationBuffers* deformation = draws.anyDeformed ? mDeformation.get() : nullptr;
    gatherLights(scene, camera, settings);

    FrameStats stats;
    stats.drawCount = draws.items.size();
    stats.outOfView = draws.outOfView;
    stats.lightCount = mLightTable.size();
    stats.skippedPrimitives = gpu.skippedPrimitives();

    // The shadow pass's timer brackets only frames that render a map.
    const bool timeShadows = anyShadowCaster(scene, settings) || !skip;
    if (timeShadows)
        mTimer.begin("shadow");
    const ShadowPass::Outputs& shadows =
        mShadowPass->execute({scene, gpu, draws, frame, settings.shadows, mLightTable.sceneLights(),
                              mLightTable.lightIds(), skip, deformation});
    if (timeShadows)
        mTimer.end();
    addShadowStats(shadows, stats);

    copyShadows(shadows, mLightTable);
    mLightTable.arrange(shadows.maps2D.size(), shadows.cubeCount(), frame.cameraPosition,
                        settings.shadows.constantBias);
    stats.clusteredLights = clusterLights(frame, settings);
    chooseFramePath(frame, settings, shutterVelocity);

    mTimer.begin("main");
    // Reversed-Z needs a 0..1 clip depth; only the main pass uses it (the shadow maps keep GL's
    // -1..1), so it is restored right after.
    if (frame.reversedZ)
        glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    const ForwardPhongPass::Outputs main =
        mForwardPass->execute({gpu, draws, frame, settings, mLightTable.gpuLights(), shadows,
                               mTargets, shutterVelocity ? motion : nullptr, deformation,
                               mLastFrameDirect, stats.clusteredLights ? &mClusters : nullptr});
    if (frame.reversedZ)
        glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    mTimer.end();
    stats.passes.main = 1;
    stats.mainDraws = main.draws;
    stats.instancesDrawn = main.instances;
    stats.programSwitches += main.programSwitches;

    blurAndDisplay(frame, settings, stats);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    stats.gpuTimes = mTimer.collect();
    stats.targetBytes = mTargets.bytes();
    stats.shadowMapBytes = mShadowPass->allocatedBytes();
    return stats;
}

void Renderer::gatherLights(const Scene& scene, const CameraView& camera,
                            const RenderSettings& settings) {
    mLightTable.gather(scene);
    if (const std::optional<PhongLight> light = defaultLight(mLightTable.size(), settings, camera))
        mLightTable.addDefaultLight(*light);
}

bool Renderer::anyShadowCaster(const Scene& scene, const RenderSettings& settings) const {
    return settings.shadows.enabled && !mDraws->items.empty() &&
           std::any_of(
               mLightTable.lightIds().begin(), mLightTable.lightIds().end(),
               [&](LightId id) { return !id.valid() || scene.lights[id.index()].castsShadows; });
}

bool Renderer::clusterLights(const FrameContext& frame, const RenderSettings& settings) {
    // Clustered light lists when enough lights have a range (RenderSettings::
    // clusteredLightThreshold); directional and unranged lights are lit everywhere.
    const bool clustered =
        settings.clusteredLightThreshold > 0 &&
        mLightTable.rangedLightCount() >= size_t(settings.clusteredLightThreshold) &&
        LightClusters::supports(frame);
    if (clustered)
        mClusters.build(frame, mLightTable.clusterLights());
    return clustered;
}

void Renderer::chooseFramePath(const FrameContext& frame, const RenderSettings& settings,
                               bool shutterVelocity) {
    // No pixel moves when the camera and (for object velocities) every drawn node stand
    // still: every velocity is below the blur's half-pixel threshold, where the blur returns
    // the pixel untouched, so the display may read the unblurred colour instead.
    // (Whole view-projections, so a projection that changes since the previous frame counts.)
    const bool cameraMoved = frame.viewProjection() != frame.previousViewProjection();
    // (Shutter velocities come from the open/close matrices: always blurred.)
    const bool anyMotion =
        shutterVelocity || cameraMoved ||
        (settings.motionBlur.source == VelocitySource::Object && mDraws->anyNodeMoved);
    mLastFrameBlurred = settings.motionBlur.enabled && (anyMotion || !settings.skipUnneededWork);
    mBlurredColorReady = false;
    // A frame that does not blur needs no HDR target nor velocity: the main pass writes the
    // display value itself. Blended draws blend in linear colour, so they keep the HDR path.
    mLastFrameDirect = !mLastFrameBlurred && !settings.keepHdr && !settings.shadowFactorOutput &&
                       mDraws->firstBlended == mDraws->items.size();
    mTargets.resize(settings.width, settings.height, settings.depth.format,
                    settings.shadowFactorOutput, !mLastFrameDirect);
}

void Renderer::blurAndDisplay(const FrameContext& frame, const RenderSettings& settings,
                              FrameStats& stats) {
    using Destination = MotionBlurPass::Destination;
    if (mLastFrameBlurred) {
        stats.passes.blur = 1;
        stats.blurRan = true;
        ++stats.programSwitches;
    }
    if (mLastFrameBlurred && settings.motionBlur.fuseWithDisplay) {
        // One pass: blurred on the way to the display target; with keepHdr the same draw keeps
        // the blurred HDR colour for readHdr().
        mTimer.begin("display");
        mMotionBlurPass->execute(
            {mTargets, frame, settings,
             settings.keepHdr ? Destination::DisplayAndBlurredColor : Destination::Display});
        mTimer.end();
        mBlurredColorReady = settings.keepHdr;
    } else if (!mLastFrameDirect) {
        if (mLastFrameBlurred) {
            mTimer.begin("motion-blur");
            mMotionBlurPass->execute({mTargets, frame, settings, Destination::BlurredColor});
            mTimer.end();
            mBlurredColorReady = true;
        }
        mTimer.begin("display");
        mDisplayPass->execute(
            {mTargets, mLastFrameBlurred ? mTargets.blurredColor.id() : mTargets.hdrColor.id(),
             settings});
        mTimer.end();
    }
    if (!mLastFrameDirect) {
        stats.passes.display = 1;
        ++stats.programSwitches;
    }
}

RgbaImage8 Renderer::readDisplay() const {
    RgbaImage8 image;
    image.width = mTargets.width();
    image.height = mTargets.height();
    image.pixels.resize(size_t(image.width) * image.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTextureImage(mTargets.display.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      GLsizei(image.pixels.size()), image.pixels.data());
    flipRows(image);
    return image;
}

void Renderer::requireHdr(const char* function) const {
    if (mLastFrameDirect)
        throw std::logic_error(std::string("Renderer::") + function +
                               "(): the last frame went straight to the display target (it did "
                               "not blur), so it has no HDR image; render it with "
                               "RenderSettings::keepHdr");
}

RgbaImageF Renderer::readHdr() const {
    requireHdr("readHdr");
    if (!mLastFrameBlurred)
        return readFloat(mTargets.hdrColor, mTargets.width(), mTargets.height());
    if (!mBlurredColorReady)
        throw std::logic_error("Renderer::readHdr(): the last frame's motion blur went straight "
                               "into the display target (MotionBlurSettings::fuseWithDisplay), so "
                               "it has no blurred HDR image; render it with "
                               "RenderSettings::keepHdr");
    return readFloat(mTargets.blurredColor, mTargets.width(), mTargets.height());
}

RgbaImageF Renderer::readUnblurredHdr() const {
    requireHdr("readUnblurredHdr");
    return readFloat(mTargets.hdrColor, mTargets.width(), mTargets.height());
}

RgbaImageF Renderer::readShadowFactors() const {
    if (!mTargets.hasShadowFactors())
        throw std::logic_error("Renderer::readShadowFactors(): the last frame was rendered "
                               "without RenderSettings::shadowFactorOutput");
    return readFloat(mTargets.shadowFactors, mTargets.width(), mTargets.height());
}

RgbaImageF Renderer::readVelocity() const {
    requireHdr("readVelocity");
    return readFloat(mTargets.velocity, mTargets.width(), mTargets.height());
}

} // namespace penumbra
