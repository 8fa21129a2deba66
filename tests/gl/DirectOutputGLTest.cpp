// A frame that does not blur renders straight into the 8-bit display target (tone mapping at the
// end of phong.frag, no HDR targets, no display pass): its image against the same frame through
// the HDR targets and the display pass (RenderSettings::keepHdr), pixel by pixel. The only
// allowed difference is the HDR target's 16-bit float rounding: at most 1 level per channel.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

using namespace penumbra;
using namespace penumbra::test;

namespace {

struct Comparison {
    int maxDifference = 0;      // levels, over R, G, B, A
    size_t differingValues = 0; // channel values that differ at all
    size_t litPixels = 0;       // pixels of the direct image that are not the background
};

// Renders `scene` once straight to the display and once through the HDR targets.
Comparison renderBothWays(const Scene& scene, const CameraView& view, RenderSettings settings) {
    Renderer renderer;
    settings.keepHdr = false;
    const FrameStats direct = renderer.render(scene, view, settings);
    CHECK(direct.passes.display == 0);
    CHECK_FALSE(renderer.lastFrameHasHdr());
    const RgbaImage8 directImage = renderer.readDisplay();

    settings.keepHdr = true;
    const FrameStats kept = renderer.render(scene, view, settings);
    CHECK(kept.passes.display == 1);
    CHECK(renderer.lastFrameHasHdr());
    const RgbaImage8 hdrImage = renderer.readDisplay();

    REQUIRE(directImage.pixels.size() == hdrImage.pixels.size());
    Comparison c;
    const uint8_t* background = &directImage.pixels[0]; // the top-left corner
    for (size_t i = 0; i < directImage.pixels.size(); ++i) {
        const int delta = std::abs(int(directImage.pixels[i]) - int(hdrImage.pixels[i]));
        c.maxDifference = std::max(c.maxDifference, delta);
        c.differingValues += delta != 0 ? 1 : 0;
    }
    for (size_t p = 0; p < directImage.pixels.size(); p += 4)
        c.litPixels += std::equal(background, background + 4, &directImage.pixels[p]) ? 0 : 1;
    return c;
}

// A box and a sphere over a floor under a sun, a spot and a point light, one surface emitting
// past the 8-bit range, in front of a grey-blue background.
struct TestScene {
    Scene scene;
    NodeId camera;
};

TestScene makeTestScene() {
    TestScene s;
    SceneBuilder builder;
    builder.addMesh(makeBox(glm::vec3(0.5f)),
                    builder.addMaterial(matteMaterial({0.8f, 0.6f, 0.4f})),
                    glm::dvec3(-0.7, 0.5, 0.0));
    Material shiny = matteMaterial({0.2f, 0.4f, 0.9f});
    shiny.roughnessFactor = 0.3f;
    builder.addMesh(makeSphere(0.5, 24, 12), builder.addMaterial(shiny), glm::dvec3(0.8, 0.5, 0.2));
    Material glowing = matteMaterial({0.1f, 0.1f, 0.1f});
    glowing.emissiveFactor = glm::vec3(1.0f, 0.5f, 0.2f);
    glowing.emissiveStrength = 3.0f;
    builder.addMesh(makeBox(glm::vec3(0.2f)), builder.addMaterial(glowing),
                    glm::dvec3(0.0, 0.2, 1.2));
    builder.addMesh(makePlane(4.0f), builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f})),
                    glm::dvec3(0.0));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 2.0f;
    builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.3, -1.0, -0.2)));
    Light spot;
    spot.type = LightType::Spot;
    spot.intensity = 20.0f;
    spot.outerConeAngle = 0.6f;
    builder.addLight(spot, aimAlong(glm::dvec3(-2.0, 3.0, 1.0), glm::dvec3(2.0, -3.0, -1.0)));
    Light point;
    point.type = LightType::Point;
    point.intensity = 10.0f;
    point.castsShadows = false;
    builder.addLight(point, aimAlong(glm::dvec3(1.5, 2.0, 1.5), glm::dvec3(0.0, -1.0, 0.0)));
    Camera camera;
    camera.yfov = 0.9;
    camera.znear = 0.1;
    camera.zfar = 50.0;
    // High enough that the floor ends below the top rows: the corner shows the background.
    s.camera = builder.addCamera(camera, glm::dvec3(0.0, 2.0, 5.0), glm::dvec3(0.0, 0.8, 0.0));
    s.scene = builder.finish();
    s.scene.update(0.0); // previous == current: nothing moves
    return s;
}

RenderSettings smallSettings() {
    RenderSettings settings;
    settings.width = 96;
    settings.height = 64;
    settings.shadows.mapSize = 256;
    settings.clearColor = glm::vec4(0.2f, 0.3f, 0.5f, 1.0f);
    return settings;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("direct output: the bundled demo scene's image matches the HDR path within 1 "
              "level") {
        requireGlContext();
        LoadReport report;
        std::optional<Scene> scene = loadGltf(PENUMBRA_DEFAULT_SCENE, report);
        INFO(report.error);
        REQUIRE(scene);
        scene->update(1.0 - 1.0 / 30.0);
        scene->update(1.0);
        const auto cameras = scene->cameraNodes();
        REQUIRE_FALSE(cameras.empty());
        const CameraView view = CameraView::fromNode(*scene, cameras[0]);
        RenderSettings settings;
        settings.width = 160;
        settings.height = 90;
        settings.shadows.mapSize = 512;
        settings.motionBlur.enabled = false; // the demo moves: only an unblurred frame goes direct
        for (ToneMapping mapping : {ToneMapping::Clamp, ToneMapping::Aces}) {
            CAPTURE(toString(mapping));
            settings.toneMapping = mapping;
            settings.exposure = mapping == ToneMapping::Aces ? 1.5f : 1.0f;
            const Comparison c = renderBothWays(*scene, view, settings);
            MESSAGE(std::string(toString(mapping)) << ": max " << c.maxDifference << ", "
                                                   << c.differingValues << " values differ");
            CHECK(c.maxDifference <= 1);
            CHECK(c.litPixels > size_t(160 * 90 / 2)); // the scene fills the frame
        }
    }

    TEST_CASE("direct output: a test scene's image matches the HDR path within 1 level for every "
              "tone mapping") {
        requireGlContext();
        const TestScene s = makeTestScene();
        const CameraView view = CameraView::fromNode(s.scene, s.camera);
        for (ToneMapping mapping : {ToneMapping::Clamp, ToneMapping::Reinhard, ToneMapping::Aces}) {
            CAPTURE(toString(mapping));
            RenderSettings settings = smallSettings();
            settings.toneMapping = mapping;
            settings.exposure = mapping == ToneMapping::Clamp ? 1.0f : 2.0f;
            // Motion blur on: nothing moves, so the frame skips the blur and goes direct.
            const Comparison c = renderBothWays(s.scene, view, settings);
            MESSAGE(std::string(toString(mapping)) << ": max " << c.maxDifference << ", "
                                                   << c.differingValues << " values differ");
            CHECK(c.maxDifference <= 1);
            CHECK(c.litPixels > size_t(96 * 64 / 3)); // measured: 3032 of 6144
            CHECK(c.litPixels < size_t(96 * 64));     // and the background shows
        }
    }

    TEST_CASE("direct output: blended draws, motion and the shadow-factor output keep the HDR "
              "path") {
        requireGlContext();
        TestScene s = makeTestScene();
        const CameraView still = CameraView::fromNode(s.scene, s.camera);
        Renderer renderer;
        const RenderSettings settings = smallSettings();
        CHECK(renderer.render(s.scene, still, settings).passes.display == 0);

        // A moving camera blurs.
        CameraView moving = still;
        moving.previousWorld[3].x -= 0.2;
        const FrameStats blurred = renderer.render(s.scene, moving, settings);
        CHECK(blurred.blurRan);
        CHECK(blurred.passes.display == 1);
        CHECK(renderer.lastFrameHasHdr());

        RenderSettings factors = settings;
        factors.shadowFactorOutput = true;
        CHECK(renderer.render(s.scene, still, factors).passes.display == 1);
        CHECK(renderer.lastFrameHasHdr());

        // Blended surfaces blend in linear colour: the HDR target, then the display pass.
        SceneBuilder builder;
        Material glass = matteMaterial({0.2f, 0.8f, 0.3f});
        glass.baseColorFactor.a = 0.5f;
        glass.alphaMode = AlphaMode::Blend;
        builder.addMesh(makeBox(glm::vec3(0.5f)), builder.addMaterial(glass), glm::dvec3(0.0));
        const NodeId camera =
            builder.addCamera(Camera{}, glm::dvec3(0.0, 1.0, 3.0), glm::dvec3(0.0));
        Scene blended = builder.finish();
        blended.update(0.0);
        const FrameStats blendedStats = renderer.render(blended, camera, settings);
        CHECK_FALSE(blendedStats.blurRan);
        CHECK(blendedStats.passes.display == 1);
        CHECK(renderer.lastFrameHasHdr());
    }

    TEST_CASE("direct output: reading the HDR images of a frame rendered direct is an error") {
        requireGlContext();
        const TestScene s = makeTestScene();
        Renderer renderer;
        renderer.render(s.scene, s.camera, smallSettings());
        REQUIRE_FALSE(renderer.lastFrameHasHdr());
        const std::string tail = "(): the last frame went straight to the display target (it did "
                                 "not blur), so it has no HDR image; render it with "
                                 "RenderSettings::keepHdr";
        CHECK_THROWS_WITH_AS(renderer.readHdr(), ("Renderer::readHdr" + tail).c_str(),
                             std::logic_error);
        CHECK_THROWS_WITH_AS(renderer.readUnblurredHdr(),
                             ("Renderer::readUnblurredHdr" + tail).c_str(), std::logic_error);
        CHECK_THROWS_WITH_AS(renderer.readVelocity(), ("Renderer::readVelocity" + tail).c_str(),
                             std::logic_error);
        // The display image is there: the floor below the centre is not the background.
        const RgbaImage8 display = renderer.readDisplay();
        REQUIRE(display.width == 96);
        const size_t belowCentre = (size_t(48) * 96 + 48) * 4;
        CHECK_FALSE(std::equal(display.pixels.begin(), display.pixels.begin() + 4,
                               display.pixels.begin() + std::ptrdiff_t(belowCentre)));
    }

} // TEST_SUITE
