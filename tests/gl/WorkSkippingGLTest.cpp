// Work skipping (RenderSettings::skipUnneededWork): the passes and draws a frame runs, read
// from FrameStats, for scenes whose answer is known (nothing casts, nothing moves, a caster
// moves, the camera moves), and the images with skipping on and off, bit for bit.

#include "GlTestContext.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <string>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 64;

// A box over a floor, lit by a directional light, a spot and a point light (three maps: two
// 2D maps and one cube map), seen from above and in front.
struct SkipScene {
    Scene scene;
    NodeId box, camera;
};

SkipScene makeSkipScene(bool lightsCast) {
    SkipScene s;
    SceneBuilder builder;
    s.box = builder.addMesh(makeBox(glm::vec3(0.5f)),
                            builder.addMaterial(matteMaterial({0.8f, 0.6f, 0.4f})),
                            glm::dvec3(0.0, 0.5, 0.0));
    builder.addMesh(makePlane(4.0f), builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f})),
                    glm::dvec3(0.0));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 2.0f;
    sun.castsShadows = lightsCast;
    builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.3, -1.0, -0.2)));
    Light spot;
    spot.type = LightType::Spot;
    spot.intensity = 20.0f;
    spot.outerConeAngle = 0.6f;
    spot.castsShadows = lightsCast;
    builder.addLight(spot, aimAlong(glm::dvec3(-2.0, 3.0, 1.0), glm::dvec3(2.0, -3.0, -1.0)));
    Light point;
    point.type = LightType::Point;
    point.intensity = 10.0f;
    point.castsShadows = lightsCast;
    builder.addLight(point, aimAlong(glm::dvec3(1.5, 2.0, 1.5), glm::dvec3(0.0, -1.0, 0.0)));
    Camera camera;
    camera.yfov = 0.9;
    camera.znear = 0.1;
    camera.zfar = 50.0;
    s.camera = builder.addCamera(camera, glm::dvec3(0.0, 3.0, 5.0), glm::dvec3(0.0, 0.3, 0.0));
    s.scene = builder.finish();
    s.scene.update(0.0); // previous == current: nothing moves yet
    return s;
}

// keepHdr: the frames keep their HDR targets (readHdr()), so a frame that skips the blur
// takes the same path as one that runs it; off, a still frame renders straight to the display.
RenderSettings skipSettings(bool skip, bool keepHdr = true) {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.motionBlur.shutter = 1.0f;
    settings.skipUnneededWork = skip;
    settings.keepHdr = keepHdr;
    return settings;
}

void moveBox(SkipScene& s, double x) {
    Transform moved;
    moved.translation = glm::dvec3(x, 0.5, 0.0);
    s.scene.setTransform(s.box, moved);
    s.scene.update(0.0);
}

struct Frame {
    FrameStats stats;
    RgbaImage8 display;
    RgbaImageF hdr;
};

Frame renderFrame(Renderer& renderer, const Scene& scene, const CameraView& camera,
                  const RenderSettings& settings) {
    Frame frame;
    frame.stats = renderer.render(scene, camera, settings);
    frame.display = renderer.readDisplay();
    frame.hdr = renderer.readHdr();
    return frame;
}

// The camera node's view, moved sideways since the previous frame.
CameraView movingCamera(const SkipScene& s, double shift) {
    CameraView view = CameraView::fromNode(s.scene, s.camera);
    view.previousWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(-shift, 0.0, 0.0)) * view.world;
    return view;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("work skipping: lights that cast nothing run no shadow pass") {
        requireGlContext();
        SkipScene s = makeSkipScene(false);
        Renderer renderer;
        const CameraView camera = CameraView::fromNode(s.scene, s.camera);
        const FrameStats stats = renderer.render(s.scene, camera, skipSettings(true, false));
        CHECK(stats.passes.shadow == 0);
        CHECK(stats.shadowDraws == 0);
        CHECK(stats.shadowMaps == 0);
        CHECK(stats.shadowMapBytes == 0);
        CHECK(stats.passes.main == 1);
        CHECK(stats.mainDraws == 2);
        // Nothing moves on the first frame: no blur, so the main pass writes the display image
        // itself (no display pass), and no "shadow", "motion-blur" or "display" timer.
        CHECK(stats.passes.display == 0);
        CHECK_FALSE(stats.blurRan);
        CHECK(stats.passes.blur == 0);
        REQUIRE(stats.gpuTimes.size() == 1);
        CHECK(std::string(stats.gpuTimes[0].pass) == "main");
        CHECK_FALSE(renderer.lastFrameHasHdr());
        // Depth and display (4 + 4 bytes) only: no HDR colour, velocity or blurred colour.
        CHECK(stats.targetBytes == size_t(kSize) * kSize * (4 + 4));

        // Keeping the HDR image: HDR colour and velocity (8 + 4 bytes), depth and blurred
        // colour (4 + 8), display (4), and the display pass again.
        const FrameStats kept = renderer.render(s.scene, camera, skipSettings(true, true));
        CHECK(kept.passes.display == 1);
        REQUIRE(kept.gpuTimes.size() == 2);
        CHECK(std::string(kept.gpuTimes[1].pass) == "display");
        CHECK(renderer.lastFrameHasHdr());
        CHECK(kept.targetBytes == size_t(kSize) * kSize * (8 + 4 + 4 + 8 + 4));
    }

    TEST_CASE("work skipping: a still scene's second frame reuses every map and skips the blur") {
        requireGlContext();
        SkipScene s = makeSkipScene(true);
        Renderer renderer;
        const CameraView camera = CameraView::fromNode(s.scene, s.camera);
        const FrameStats first = renderer.render(s.scene, camera, skipSettings(true));
        CHECK(first.shadowMaps == 3);
        CHECK(first.shadowMapsRendered == 3);
        CHECK(first.shadowMapsReused == 0);
        CHECK(first.passes.shadow == 1 + 1 + 6); // two 2D maps, six cube faces
        // Both meshes into each map, except where a mesh lies wholly behind a cube face (the
        // point light is at (1.5, 2, 1.5), the box within x, z in [-0.5, 0.5], y in [0, 1], the
        // floor at y = 0): the box is behind the +X, +Y and +Z faces, the floor behind +Y.
        CHECK(first.shadowDraws == 8 * 2 - 4);
        CHECK(first.mainDraws == 2);
        // 1024^2 texels of 4 bytes: two 2D maps and six cube faces.
        CHECK(first.shadowMapBytes == size_t(1024) * 1024 * 4 * 8);

        const FrameStats second = renderer.render(s.scene, camera, skipSettings(true, false));
        CHECK(second.shadowMaps == 3);
        CHECK(second.shadowMapsRendered == 0);
        CHECK(second.shadowMapsReused == 3);
        CHECK(second.passes.shadow == 0);
        CHECK(second.shadowDraws == 0);
        CHECK_FALSE(second.blurRan);
        CHECK(second.passes.main == 1);
        CHECK(second.passes.display == 0); // straight to the display
        // The main pass only: one program (both meshes share a variant).
        CHECK(second.programSwitches == 1);

        // Skipping off: the same frame runs every pass again.
        const FrameStats full = renderer.render(s.scene, camera, skipSettings(false));
        CHECK(full.shadowMapsRendered == 3);
        CHECK(full.shadowDraws == 16); // no culling either
        CHECK(full.blurRan);
        CHECK(full.passes.blur == 1);
    }

    TEST_CASE("work skipping: a moving caster re-renders the maps and runs the blur") {
        requireGlContext();
        SkipScene s = makeSkipScene(true);
        Renderer renderer;
        const CameraView camera = CameraView::fromNode(s.scene, s.camera);
        renderer.render(s.scene, camera, skipSettings(true));
        moveBox(s, 0.3);
        const FrameStats moved = renderer.render(s.scene, camera, skipSettings(true));
        CHECK(moved.shadowMapsRendered == 3);
        CHECK(moved.shadowMapsReused == 0);
        CHECK(moved.shadowDraws == 12);
        CHECK(moved.blurRan);
        // The box stops: its previous matrix is the moved one, so the next frame is still.
        s.scene.update(0.0);
        const FrameStats stopped = renderer.render(s.scene, camera, skipSettings(true));
        CHECK(stopped.shadowMapsReused == 3);
        CHECK_FALSE(stopped.blurRan);
    }

    TEST_CASE("work skipping: a moving camera runs the blur and keeps the light-fixed maps") {
        requireGlContext();
        SkipScene s = makeSkipScene(true);
        Renderer renderer;
        renderer.render(s.scene, CameraView::fromNode(s.scene, s.camera), skipSettings(true));
        const FrameStats stats = renderer.render(s.scene, movingCamera(s, 0.2), skipSettings(true));
        CHECK(stats.blurRan);
        CHECK(stats.passes.blur == 1);
        // The spot and point maps do not depend on the camera; the directional map is fitted to
        // the camera's frustum, and the camera is where it was, so it is reused too.
        CHECK(stats.shadowMapsReused == 3);
        // Camera velocities only: the camera moved, so the blur runs there too.
        RenderSettings cameraVelocity = skipSettings(true);
        cameraVelocity.motionBlur.source = VelocitySource::Camera;
        CHECK(renderer.render(s.scene, movingCamera(s, 0.2), cameraVelocity).blurRan);
    }

    TEST_CASE("work skipping: a point light whose range misses the view gets no map") {
        requireGlContext();
        SceneBuilder builder;
        builder.addMesh(makeBox(glm::vec3(0.5f)),
                        builder.addMaterial(matteMaterial(glm::vec3(0.5f))), glm::dvec3(0.0));
        Light point;
        point.type = LightType::Point;
        point.range = 2.0f;
        builder.addLight(point, aimAlong(glm::dvec3(0.0, 0.0, 20.0), glm::dvec3(0.0, 0.0, 1.0)));
        Light near = point;
        builder.addLight(near, aimAlong(glm::dvec3(0.0, 1.5, 0.0), glm::dvec3(0.0, -1.0, 0.0)));
        Camera camera;
        camera.yfov = 0.8;
        camera.znear = 0.1;
        camera.zfar = 15.0;
        // Looking down -Z from z = 5: the light at z = 20 with range 2 is behind the camera.
        const NodeId cameraNode =
            builder.addCamera(camera, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
        Scene scene = builder.finish();
        scene.update(0.0);
        Renderer renderer;
        const FrameStats skipped = renderer.render(scene, cameraNode, skipSettings(true));
        CHECK(skipped.culledShadowLights == 1);
        CHECK(skipped.shadowMaps == 1);
        const RgbaImageF withCulling = renderer.readHdr();
        const FrameStats full = renderer.render(scene, cameraNode, skipSettings(false));
        CHECK(full.culledShadowLights == 0);
        CHECK(full.shadowMaps == 2);
        CHECK(renderer.readHdr().pixels == withCulling.pixels);
    }

    TEST_CASE("work skipping: images with skipping on and off are identical bit for bit") {
        requireGlContext();
        SkipScene a = makeSkipScene(true);
        SkipScene b = makeSkipScene(true);
        Renderer skipping, full;
        // Still, still, caster moved, caster stopped, camera moving, still again.
        for (int step = 0; step < 6; ++step) {
            CAPTURE(step);
            if (step == 2) {
                moveBox(a, 0.4);
                moveBox(b, 0.4);
            }
            if (step == 3) {
                a.scene.update(0.0);
                b.scene.update(0.0);
            }
            const double shift = step == 4 ? 0.3 : 0.0;
            const Frame on =
                renderFrame(skipping, a.scene, movingCamera(a, shift), skipSettings(true));
            const Frame off =
                renderFrame(full, b.scene, movingCamera(b, shift), skipSettings(false));
            CHECK(off.stats.blurRan);
            CHECK(off.stats.shadowMapsRendered == 3);
            CHECK(on.stats.blurRan == (step == 2 || step == 4));
            // The maps follow the casters as last rendered: only the first frame and the move.
            CHECK(on.stats.shadowMapsRendered == (step == 0 || step == 2 ? 3 : 0));
            CHECK(on.display.pixels == off.display.pixels);
            CHECK(on.hdr.pixels == off.hdr.pixels);
        }
    }

} // TEST_SUITE
