#include "render/Renderer.h"

#include "render/DeformationBuffers.h"
#include "render/DrawList.h"
#include "render/GpuLight.h"
#include "render/GpuScene.h"
#include "render/ShaderConstants.h"
#include "render/passes/DisplayPass.h"
#include "render/passes/ForwardPhongPass.h"
#include "render/passes/MotionBlurPass.h"
#include "render/passes/ShadowPass.h"

#include "scenegraph/PhongMapping.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace penumbra {

namespace {

// Digest eq. 2.x light state in camera-relative world space, plus the light's shadow.
GpuLight packLight(const PhongLight& light, const LightShadow& shadow, const FrameContext& frame,
                   const ShadowSettings& settings) {
    GpuLight gpu;
    if (light.position.w == 0.0)
        gpu.position = glm::vec4(glm::vec3(light.position), 0.0f);
    else
        gpu.position =
            glm::vec4(glm::vec3(glm::dvec3(light.position) - frame.cameraPosition), 1.0f);
    gpu.spotDirection = glm::vec4(glm::vec3(light.spotDirection), 0.0f);
    gpu.ambient = light.ambient;
    gpu.diffuse = light.diffuse;
    gpu.specular = light.specular;
    const float type = light.type == LightType::Directional ? float(LIGHT_DIRECTIONAL)
                       : light.type == LightType::Point     ? float(LIGHT_POINT)
                                                            : float(LIGHT_SPOT);
    gpu.cone = glm::vec4(light.cosInnerCone, light.cosOuterCone, light.range, type);
    gpu.attenuation = glm::vec4(light.constantAttenuation, light.linearAttenuation,
                                light.quadraticAttenuation, 0.0f);
    gpu.shadow = glm::ivec4(shadow.slot, shadow.cube ? 1 : 0, 0, 0);
    gpu.shadowParams =
        glm::vec4(settings.constantBias, shadow.normalOffset, shadow.nearPlane, shadow.farPlane);
    gpu.shadowMatrix = shadow.matrix;
    return gpu;
}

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

void Renderer::forgetScene() {
    mShadowPass->invalidate();
    mDraws->items.clear(); // it points into the GpuScene
    mGpuScene.reset();
    mUploadedScene = nullptr;
}

void Renderer::redrawShadowMaps() {
    mShadowPass->invalidate();
}

FrameStats Renderer::render(const Scene& scene, const CameraView& camera,
                            const RenderSettings& settings) {
    return render(scene, camera, settings, nullptr);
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

// RenderSettings::defaultLight: a directional light fixed to the camera, its -Z axis along
// (0.4, -0.6, -1) in camera space (rotation only).
PhongLight cameraLight(const CameraView& camera) {
    Light light;
    light.type = LightType::Directional;
    light.intensity = 3.0f;
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.4, -0.6, -1.0));
    const glm::dmat4 aim = glm::inverse(glm::lookAt(glm::dvec3(0.0), d, glm::dvec3(0, 1, 0)));
    glm::dmat4 cameraRotation = camera.world;
    cameraRotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    return toPhongLight(light, cameraRotation * aim);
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

// The order phong.frag reads: 2D map slot i at i, cube slot i after the 2D maps, then the
// unshadowed lights in scene order.
void orderLightsForShader(const std::vector<PhongLight>& lights, const ShadowPass::Outputs& shadows,
                          const FrameContext& frame, const ShadowSettings& settings,
                          std::vector<GpuLight>& gpuLights, std::vector<PhongLight>& frameLights) {
    gpuLights.resize(lights.size());
    frameLights.resize(lights.size());
    size_t nextUnshadowed = shadows.maps2D.size() + shadows.cubeCount();
    for (size_t i = 0; i < lights.size(); ++i) {
        const LightShadow& shadow = shadows.shadows[i];
        const size_t at = shadow.slot < 0 ? nextUnshadowed++
                          : shadow.cube   ? shadows.maps2D.size() + size_t(shadow.slot)
                                          : size_t(shadow.slot);
        gpuLights[at] = packLight(lights[i], shadow, frame, settings);
        frameLights[at] = lights[i];
    }
}

} // namespace

FrameStats Renderer::render(const Scene& scene, const CameraView& camera,
                            const RenderSettings& settings, const ShutterMotion* motion) {
    const bool shutterVelocity =
        settings.motionBlur.source == VelocitySource::Shutter && settings.motionBlur.enabled;
    checkRenderArguments(scene, settings, motion, shutterVelocity);
    if (mUploadedScene != &scene || !mGpuScene) {
        mGpuScene = std::make_unique<GpuScene>(scene);
        mUploadedScene = &scene;
        mShadowPass->invalidate();
    }
    mGpuScene->setMaxAnisotropy(settings.textureAnisotropy);
    mTimer.setEnabled(settings.gpuTimers);
    const bool skip = settings.skipUnneededWork;

    const FrameContext frame =
        makeFrame(scene, camera, settings.width, settings.height, settings.depth.reversedZ);
    DrawList& draws = *mDraws;
    draws.rebuild(*mGpuScene, frame, settings.frustumCulling);
    mDeformation->update(scene, draws, shutterVelocity ? motion : nullptr);
    const DeformationBuffers* deformation = draws.anyDeformed ? mDeformation.get() : nullptr;
    gatherLights(scene, camera, settings);

    FrameStats stats;
    stats.drawCount = draws.items.size();
    stats.outOfView = draws.outOfView;
    stats.lightCount = mLights.size();
    stats.skippedPrimitives = mGpuScene->skippedPrimitives();

    // The shadow pass's timer brackets only frames that render a map.
    const bool timeShadows = anyShadowCaster(scene, settings) || !skip;
    if (timeShadows)
        mTimer.begin("shadow");
    const ShadowPass::Outputs& shadows = mShadowPass->execute(
        {scene, *mGpuScene, draws, frame, settings.shadows, mLights, mLightIds, skip, deformation});
    if (timeShadows)
        mTimer.end();
    addShadowStats(shadows, stats);

    orderLightsForShader(mLights, shadows, frame, settings.shadows, mGpuLights, mFrameLights);
    stats.clusteredLights = clusterLights(frame, settings);
    chooseFramePath(frame, settings, shutterVelocity);

    mTimer.begin("main");
    // Reversed-Z needs a 0..1 clip depth; only the main pass uses it (the shadow maps keep GL's
    // -1..1), so it is restored right after.
    if (frame.reversedZ)
        glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    const ForwardPhongPass::Outputs main =
        mForwardPass->execute({*mGpuScene, draws, frame, settings, mGpuLights, shadows, mTargets,
                               shutterVelocity ? motion : nullptr, deformation, mLastFrameDirect,
                               stats.clusteredLights ? &mClusters : nullptr});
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
    mLights.clear();
    mLightIds.clear();
    for (NodeId id : scene.activeNodes()) {
        const Node& node = scene.node(id);
        if (!node.light.valid() || node.light.index() >= scene.lights.size())
            continue;
        mLights.push_back(toPhongLight(scene.lights[node.light.index()], scene.worldMatrix(id)));
        mLightIds.push_back(node.light);
    }
    if (mLights.empty() && settings.defaultLight) {
        mLights.push_back(cameraLight(camera));
        mLightIds.push_back(LightId::invalid()); // not a scene light: casts, default map size
    }
}

bool Renderer::anyShadowCaster(const Scene& scene, const RenderSettings& settings) const {
    return settings.shadows.enabled && !mDraws->items.empty() &&
           std::any_of(mLightIds.begin(), mLightIds.end(), [&](LightId id) {
               return !id.valid() || scene.lights[id.index()].castsShadows;
           });
}

bool Renderer::clusterLights(const FrameContext& frame, const RenderSettings& settings) {
    // Clustered light lists when enough lights have a range (RenderSettings::
    // clusteredLightThreshold); directional and unranged lights are lit everywhere.
    mClusterLights.resize(mGpuLights.size());
    size_t rangedLights = 0;
    for (size_t i = 0; i < mGpuLights.size(); ++i) {
        const GpuLight& light = mGpuLights[i];
        const bool ranged = light.cone.w != 0.0f && light.cone.z > 0.0f;
        mClusterLights[i] = {glm::dvec3(glm::vec3(light.position)), ranged ? light.cone.z : 0.0};
        rangedLights += ranged ? 1 : 0;
    }
    const bool clustered = settings.clusteredLightThreshold > 0 &&
                           rangedLights >= size_t(settings.clusteredLightThreshold) &&
                           LightClusters::supports(frame);
    if (clustered)
        mClusters.build(frame, mClusterLights);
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
