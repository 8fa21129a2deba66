// The renderer against the references (docs/references.md): its shadow factors against the
// Embree ray-cast reference on a box over a plane, and the accumulated motion-blur reference
// (itself checked against the analytic profile of a linearly moving quad) against the blur pass
// with shutter velocities. The thresholds are the measured figures with a margin; the docs give
// the measurements.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "render/AccumulationReference.h"
#include "render/core/RenderPresets.h"
#include "render/reference/ErrorMetrics.h"
#include "render/reference/ShadowReference.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;

// --- Shadows: a box over a plane under a directional and a spot light -----------------------

struct ShadowScene {
    Scene scene;
    NodeId camera;
};

ShadowScene makeShadowScene() {
    SceneBuilder builder;
    const MaterialId grey = builder.addMaterial(matteMaterial(glm::vec3(0.8f)));
    builder.addMesh(makePlane(4.0f), grey, glm::dvec3(0.0));
    builder.addMesh(makeBox(glm::vec3(0.6f, 0.5f, 0.4f)), grey, glm::dvec3(0.3, 1.5, -0.2));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 2.0f;
    builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.35, -1.0, 0.25)));
    Light spot;
    spot.type = LightType::Spot;
    spot.intensity = 30.0f;
    spot.outerConeAngle = 0.6f;
    spot.innerConeAngle = 0.3f;
    const glm::dvec3 spotPosition(-1.2, 5.0, 0.8);
    builder.addLight(spot, aimAlong(spotPosition, glm::dvec3(0.3, 1.5, -0.2) - spotPosition));
    Camera camera;
    camera.yfov = 1.1;
    camera.znear = 0.1;
    camera.zfar = 40.0;
    const NodeId cameraNode = builder.addCamera(camera, {0.5, 7.0, 3.5}, {0.0, 0.0, 0.0});
    ShadowScene s{builder.finish(), cameraNode};
    s.scene.update(0.0);
    return s;
}

RenderSettings shadowSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.motionBlur.enabled = false;
    settings.shadowFactorOutput = true;
    return settings;
}

// The `accurate` preset (render/core/RenderPresets.cpp), the end of the measured trade.
RenderSettings accurateShadowSettings() {
    return withPreset(shadowSettings(), Preset::Accurate);
}

// --- Motion blur: a white unlit quad sliding along +X under an orthographic camera -----------

constexpr double kSpeed = 30.0;     // world units per second
constexpr double kFps = 30.0;       // frame interval 1/30 s
constexpr float kShutter = 0.5f;    // open half the frame: 0.5 world units of motion
constexpr double kTime = 1.0;       // the quad's centre is at x = 0 then
constexpr double kWorldWidth = 4.0; // orthographic xmag = ymag = 2

struct QuadScene {
    Scene scene;
    NodeId camera;
};

// The quad's centre x over time: linear keys (times, x).
QuadScene makeQuadScene(std::vector<float> times, std::vector<float> xs) {
    SceneBuilder builder;
    Material white;
    white.unlit = true;
    white.baseColorFactor = glm::vec4(1.0f);
    const MaterialId material = builder.addMaterial(white);
    const NodeId quad = builder.addMesh(makePlane(0.5f), material, glm::dvec3(0.0));
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = kWorldWidth / 2.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    // Looking down -Y with world -Z up the image: image x is world x.
    const NodeId cameraNode =
        builder.addCamera(camera, {0.0, 5.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, -1.0});
    QuadScene s{builder.finish(), cameraNode};
    Animation slide;
    AnimationSampler sampler;
    sampler.times = times;
    for (float x : xs)
        sampler.values.insert(sampler.values.end(), {x, 0.0f, 0.0f});
    slide.samplers.push_back(sampler);
    slide.channels.push_back({0, quad, AnimationPath::Translation});
    s.scene.animations.push_back(slide);
    return s;
}

// Sliding at kSpeed, centred at x = 0 at kTime.
QuadScene makeQuadScene() {
    return makeQuadScene({0.0f, 2.0f}, {float(-kSpeed * kTime), float(kSpeed * (2.0 - kTime))});
}

RenderSettings quadSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.defaultLight = false;
    settings.motionBlur.shutter = kShutter;
    settings.keepHdr = true; // the comparisons read the HDR images
    return settings;
}

// The time average over the shutter of "pixel centre x is covered": the overlap of the quad's
// [-0.5, 0.5] with the centre's offsets over the motion [-L/2, L/2], over L.
double analyticCoverage(int px) {
    const double x = (px + 0.5) / kSize * kWorldWidth - kWorldWidth / 2.0;
    const double length = kSpeed * kShutter / kFps;
    const double lo = std::max(x - 0.5, -length / 2.0), hi = std::min(x + 0.5, length / 2.0);
    return std::max(hi - lo, 0.0) / length;
}

CameraAtTime fromNode(NodeId node) {
    return [node](const Scene& scene, double) { return CameraView::fromNode(scene, node); };
}

} // namespace

TEST_CASE("shadow factor output: lights 0..3, -1 without geometry, an error when it is off") {
    requireGlContext();
    ShadowScene s = makeShadowScene();
    Renderer renderer;
    RenderSettings settings = shadowSettings();
    settings.shadowFactorOutput = false;
    settings.keepHdr = true; // the same path as with the factors, so the images compare exactly
    renderer.render(s.scene, s.camera, settings);
    CHECK_THROWS_WITH_AS(renderer.readShadowFactors(),
                         "Renderer::readShadowFactors(): the last frame was rendered without "
                         "RenderSettings::shadowFactorOutput",
                         std::logic_error);
    const RgbaImage8 without = renderer.readDisplay();
    renderer.render(s.scene, s.camera, shadowSettings());
    const RgbaImageF factors = renderer.readShadowFactors();
    // The extra output changes nothing in the image.
    CHECK(renderer.readDisplay().pixels == without.pixels);
    REQUIRE(renderer.frameLights().size() == 2);
    CHECK(renderer.frameLights()[0].type == LightType::Directional);
    CHECK(renderer.frameLights()[1].type == LightType::Spot);
    int empty = 0, lit = 0, shadowed = 0, thirdLight = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const float* f = factors.at(x, y);
            if (f[0] == -1.0f) {
                empty += f[1] == -1.0f && f[2] == -1.0f ? 1 : 0;
                continue;
            }
            lit += f[0] == 1.0f;
            shadowed += f[0] == 0.0f;
            thirdLight += f[2] == 1.0f && f[3] == 1.0f; // no light 2 or 3: 1
        }
    CHECK(empty > 100);
    CHECK(lit > 5000);
    CHECK(shadowed > 300);
    CHECK(thirdLight == kSize * kSize - empty);
}

TEST_CASE("frameLights holds the default light of a scene without lights") {
    requireGlContext();
    SceneBuilder builder;
    builder.addMesh(makePlane(2.0f), builder.addMaterial(matteMaterial(glm::vec3(0.5f))),
                    glm::dvec3(0.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    Renderer renderer;
    RenderSettings settings = shadowSettings();
    const CameraView view = CameraView::framing(scene, 1.0);
    renderer.render(scene, view, settings);
    REQUIRE(renderer.frameLights().size() == 1);
    const PhongLight& light = renderer.frameLights()[0];
    CHECK(light.type == LightType::Directional);
    // Towards the light: -(0.4, -0.6, -1) normalised, in the camera's frame.
    const glm::dvec3 expected =
        glm::dmat3(view.world) * -glm::normalize(glm::dvec3(0.4, -0.6, -1.0));
    CHECK(glm::length(glm::dvec3(light.position) - expected) < 1e-6);
}

TEST_CASE("renderer at the accurate shadow settings agrees with the Embree reference") {
    requireGlContext();
    ShadowScene s = makeShadowScene();
    Renderer renderer;
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    struct Case {
        const char* name;
        RenderSettings settings;
        double maxMisclassifiedPercent, maxRmse;
    };
    // Thresholds: the figures measured on Mesa llvmpipe with a margin: defaults 0.037 % / 0.018
    // at most over both lights; the accurate preset (4096 map, hw filter) 0 % / 0.0007.
    const Case cases[] = {{"defaults", shadowSettings(), 0.3, 0.03},
                          {"accurate", accurateShadowSettings(), 0.05, 0.005}};
    for (const Case& c : cases) {
        renderer.render(s.scene, view, c.settings);
        const ShadowReference reference =
            traceShadowReference(s.scene, view, kSize, kSize, renderer.frameLights());
        const RgbaImageF factors = renderer.readShadowFactors();
        for (int light = 0; light < 2; ++light) {
            const ShadowAgreement a = compareShadows(factors, reference, light);
            MESSAGE(std::string(c.name), " light ", light, ": ", a.comparedPixels, " px compared, ",
                    a.misclassifiedPercent, " % misclassified, RMSE ", a.rmse,
                    ", coverage mismatches ", a.coverageMismatches);
            CHECK(a.comparedPixels > 3000);
            CHECK(a.misclassifiedPercent <= c.maxMisclassifiedPercent);
            CHECK(a.rmse <= c.maxRmse);
            CHECK(a.coverageMismatches <= 2 * kSize); // silhouettes may differ by a pixel
        }
    }
}

TEST_CASE("accumulated reference of a sliding quad is the analytic box-filtered profile") {
    requireGlContext();
    QuadScene s = makeQuadScene();
    Renderer renderer;
    const int subFrames = 64;
    const RgbaImageF truth = renderAccumulationReference(
        renderer, s.scene, fromNode(s.camera), quadSettings(), kTime, 1.0 / kFps, subFrames);
    REQUIRE(truth.width == kSize);
    double worst = 0.0;
    int ramp = 0;
    for (int y : {kSize / 2 - 8, kSize / 2, kSize / 2 + 8}) {
        for (int x = 0; x < kSize; ++x) {
            const double expected = analyticCoverage(x);
            worst = std::max(worst, std::abs(double(truth.at(x, y)[0]) - expected));
            ramp += expected > 0.05 && expected < 0.95;
        }
    }
    MESSAGE("largest difference to the analytic profile: ", worst, " (1/K = ", 1.0 / subFrames,
            ")");
    CHECK(ramp >= 3 * 28); // two ramps of 16 pixels per row, minus their ends
    // Midpoint sampling of a covered time interval is off by at most one sub-frame.
    CHECK(worst <= 1.0 / subFrames + 1e-3);
    // The scene is left at kTime with its history one frame back.
    CHECK(glm::dvec3(s.scene.worldMatrix(NodeId{0u})[3]).x == doctest::Approx(0.0));
    CHECK(glm::dvec3(s.scene.previousWorldMatrix(NodeId{0u})[3]).x ==
          doctest::Approx(-kSpeed / kFps));
}

TEST_CASE("shutter velocities span the shutter interval and need their motion") {
    requireGlContext();
    QuadScene s = makeQuadScene();
    s.scene.resetHistory();
    s.scene.update(kTime - 1.0 / kFps);
    s.scene.update(kTime);
    Renderer renderer;
    RenderSettings settings = quadSettings();
    settings.motionBlur.source = VelocitySource::Shutter;
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    CHECK_THROWS_WITH_AS(renderer.render(s.scene, view, settings),
                         "Renderer::render(): the velocity source 'shutter' needs the shutter "
                         "motion (render(..., const ShutterMotion*))",
                         std::invalid_argument);
    ShutterMotion motion =
        ShutterMotion::evaluate(s.scene, ShutterInterval::centred(kTime, 1.0 / kFps, kShutter));
    motion.cameraOpen = motion.openWorld[s.camera.index()];
    motion.cameraClose = motion.closeWorld[s.camera.index()];
    renderer.render(s.scene, view, settings, &motion);
    // 0.5 world units over a 4-unit-wide image of 128 pixels: 16 pixels, along +X.
    const RgbaImageF velocity = renderer.readVelocity();
    CHECK(velocity.at(kSize / 2, kSize / 2)[0] * kSize == doctest::Approx(16.0).epsilon(1e-3));
    CHECK(velocity.at(kSize / 2, kSize / 2)[1] == doctest::Approx(0.0));
    // The blur pass with shutter velocities against the accumulated truth.
    settings.motionBlur.samples = 32;
    renderer.render(s.scene, view, settings, &motion);
    const RgbaImageF blurred = renderer.readHdr();
    RenderSettings objectSettings = quadSettings();
    objectSettings.motionBlur.samples = 32;
    renderer.render(s.scene, view, objectSettings);
    const RgbaImageF objectBlurred = renderer.readHdr();
    const RgbaImageF truth = renderAccumulationReference(renderer, s.scene, fromNode(s.camera),
                                                         settings, kTime, 1.0 / kFps, 64);
    const double psnrShutter = displayPsnr(blurred, truth, 1.0f, ToneMapping::Clamp);
    const double psnrObject = displayPsnr(objectBlurred, truth, 1.0f, ToneMapping::Clamp);
    MESSAGE("blur PSNR against the accumulated reference: shutter ", psnrShutter,
            " dB, previous-frame ", psnrObject, " dB");
    // Measured 20.54 dB: the gather blur does not smear the still background over the quad's
    // trail (docs/rendering.md, single-layer velocity buffer), so this is far from the truth.
    CHECK(psnrShutter >= 20.0);
    // Linear motion: previous-frame differencing gives the same velocity, so the same image.
    CHECK(std::abs(psnrShutter - psnrObject) < 0.5);
}

TEST_CASE("shutter velocities follow a start from rest that previous-frame differencing lags") {
    requireGlContext();
    // Still until t = 1, then kSpeed along +X. The frame at t = 1 + 1/120 s has its shutter
    // (half of 1/30 s) open from exactly t = 1: 0.5 world units = 16 pixels of motion. The
    // previous frame (t - 1/30) is at rest, so differencing sees 0.25 units (8 pixels) per frame,
    // blurred over half of it: 4 pixels.
    QuadScene s = makeQuadScene({0.0f, 1.0f, 2.0f}, {0.0f, 0.0f, float(kSpeed)});
    const double time = 1.0 + 1.0 / 120.0;
    s.scene.resetHistory();
    s.scene.update(time - 1.0 / kFps);
    s.scene.update(time);
    Renderer renderer;
    RenderSettings settings = quadSettings();
    settings.motionBlur.samples = 32;
    settings.motionBlur.source = VelocitySource::Shutter;
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    ShutterMotion motion =
        ShutterMotion::evaluate(s.scene, ShutterInterval::centred(time, 1.0 / kFps, kShutter));
    motion.cameraOpen = motion.openWorld[s.camera.index()];
    motion.cameraClose = motion.closeWorld[s.camera.index()];
    renderer.render(s.scene, view, settings, &motion);
    const int centre = kSize / 2 + 8; // the quad's centre is at x = 0.25: 8 pixels right
    const RgbaImageF velocity = renderer.readVelocity();
    CHECK(velocity.at(centre, kSize / 2)[0] * kSize == doctest::Approx(16.0).epsilon(1e-3));
    const RgbaImageF shutterBlurred = renderer.readHdr();
    RenderSettings object = settings;
    object.motionBlur.source = VelocitySource::Object;
    renderer.render(s.scene, view, object);
    CHECK(renderer.readVelocity().at(centre, kSize / 2)[0] * kSize ==
          doctest::Approx(8.0).epsilon(1e-3));
    const RgbaImageF objectBlurred = renderer.readHdr();
    const RgbaImageF truth = renderAccumulationReference(renderer, s.scene, fromNode(s.camera),
                                                         settings, time, 1.0 / kFps, 64);
    // Over the pixels the quad covers at `time` (where the gather blur has a velocity), the
    // shutter blur is the truth's ramp; the lagging one is too short.
    auto rmseOnQuad = [&](const RgbaImageF& image) {
        double squares = 0.0;
        int count = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                if (velocity.at(x, y)[0] != 0.0f) {
                    const double d = double(image.at(x, y)[0]) - double(truth.at(x, y)[0]);
                    squares += d * d;
                    ++count;
                }
        REQUIRE(count > 500);
        return std::sqrt(squares / count);
    };
    const double shutterRmse = rmseOnQuad(shutterBlurred), objectRmse = rmseOnQuad(objectBlurred);
    MESSAGE("start from rest, RMSE on the quad against the accumulated reference: shutter ",
            shutterRmse, ", previous-frame ", objectRmse);
    CHECK(shutterRmse < 0.02);
    CHECK(objectRmse > 0.1);
    CHECK(objectRmse > 4.0 * shutterRmse);
}
