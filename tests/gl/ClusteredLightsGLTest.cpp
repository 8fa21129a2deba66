// Clustered light lists (RenderSettings::clusteredLightThreshold, render/core/LightClusters.h):
// 64 ranged point lights over a floor and boxes, plus a shadowed sun, a shadowed ranged spot, an
// unranged point light and one whose range reaches everything, render the same image clustered and
// looping over every light; the variant is taken only from the threshold's count of ranged lights
// on.

#include "GlTestContext.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace penumbra;
using namespace penumbra::test;

namespace {

Scene makeLitStreet(int rangedLights) {
    SceneBuilder builder;
    const MaterialId floor = builder.addMaterial(matteMaterial({0.6f, 0.6f, 0.6f}));
    Material shiny = matteMaterial({0.7f, 0.4f, 0.3f});
    shiny.roughnessFactor = 0.3f;
    const MaterialId boxes = builder.addMaterial(shiny);
    builder.addMesh(makePlane(20.0f), floor, glm::dvec3(0.0));
    for (int i = 0; i < 8; ++i)
        builder.addMesh(makeBox(glm::vec3(0.8f, 1.5f, 0.8f)), boxes,
                        glm::dvec3(i % 2 ? 3.0 : -3.0, 1.5, -2.0 - 3.0 * i));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 0.3f;
    builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.4, -1.0, -0.3)));
    Light spot;
    spot.type = LightType::Spot;
    spot.intensity = 40.0f;
    spot.range = 12.0f;
    spot.outerConeAngle = 0.5f;
    builder.addLight(spot, aimAlong(glm::dvec3(0.0, 5.0, -6.0), glm::dvec3(0.2, -1.0, -0.4)));
    Light far;
    far.type = LightType::Point;
    far.intensity = 30.0f;
    far.castsShadows = false; // unranged: lit everywhere
    builder.addLight(far, aimAlong(glm::dvec3(-6.0, 6.0, -20.0), glm::dvec3(0.0, -1.0, 0.0)));
    Light wide = far; // ranged, but reaching every cluster: the unranged list's
    wide.range = 500.0f;
    wide.intensity = 10.0f;
    builder.addLight(wide, aimAlong(glm::dvec3(5.0, 4.0, -8.0), glm::dvec3(0.0, -1.0, 0.0)));
    for (int i = 0; i < rangedLights; ++i) {
        Light lamp;
        lamp.type = LightType::Point;
        lamp.intensity = 6.0f;
        lamp.range = 3.0f + float(i % 4);
        lamp.color = glm::vec3(1.0f, 0.6f + 0.1f * float(i % 4), 0.4f + 0.15f * float(i % 3));
        lamp.castsShadows = false;
        const double x = (i % 4) * 2.5 - 3.75, z = -1.0 - 1.2 * (i / 4);
        builder.addLight(
            lamp, aimAlong(glm::dvec3(x, 0.8 + 0.3 * (i % 3), z), glm::dvec3(0.0, -1.0, 0.0)));
    }
    Camera camera;
    camera.yfov = 0.8;
    camera.znear = 0.1;
    camera.zfar = 100.0;
    builder.addCamera(camera, glm::dvec3(0.5, 1.7, 4.0), glm::dvec3(0.0, 0.5, -12.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    return scene;
}

RenderSettings clusterSettings(int threshold) {
    RenderSettings settings;
    settings.width = 160;
    settings.height = 90;
    settings.clusteredLightThreshold = threshold;
    settings.keepHdr = true; // the comparison reads the unblurred HDR image
    return settings;
}

struct Frame {
    FrameStats stats;
    RgbaImage8 display;
    RgbaImageF hdr;
};

Frame renderFrame(const Scene& scene, const RenderSettings& settings) {
    Renderer renderer;
    Frame frame;
    frame.stats = renderer.render(scene, scene.cameraNodes().front(), settings);
    frame.display = renderer.readDisplay();
    frame.hdr = renderer.readUnblurredHdr();
    return frame;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("clustered lights: 64 ranged point lights give the image of the full loop") {
        requireGlContext();
        const Scene scene = makeLitStreet(64);
        const Frame full = renderFrame(scene, clusterSettings(0));
        const Frame clustered = renderFrame(scene, clusterSettings(16));
        CHECK_FALSE(full.stats.clusteredLights);
        CHECK(clustered.stats.clusteredLights);
        CHECK(clustered.stats.lightCount == 68);
        int maxDifference = 0;
        size_t differing = 0;
        for (size_t i = 0; i < full.display.pixels.size(); ++i) {
            const int d = std::abs(int(full.display.pixels[i]) - int(clustered.display.pixels[i]));
            maxDifference = std::max(maxDifference, d);
            differing += d > 0 ? 1 : 0;
        }
        MESSAGE("clustered vs full loop: max difference " << maxDifference << ", " << differing
                                                          << " channels differ");
        CHECK(maxDifference <= 1);
        // The same terms in the same order (lights skipped only where their range window is
        // 0): the HDR sums are bit-identical.
        REQUIRE(full.hdr.pixels.size() == clustered.hdr.pixels.size());
        size_t differingHdr = 0;
        for (size_t i = 0; i < full.hdr.pixels.size(); ++i)
            differingHdr +=
                std::memcmp(&full.hdr.pixels[i], &clustered.hdr.pixels[i], sizeof(float)) != 0 ? 1
                                                                                               : 0;
        CHECK(differingHdr == 0);
        // The lamps light the scene: without them it is darker (the test sees their light).
        const Frame unlit = renderFrame(makeLitStreet(0), clusterSettings(0));
        double lit = 0.0, dark = 0.0;
        for (size_t i = 0; i < full.display.pixels.size(); i += 4) {
            lit += full.display.pixels[i];
            dark += unlit.display.pixels[i];
        }
        CHECK(lit > dark * 1.2);
        dumpImage("clustered-lights", clustered.display);
    }

    TEST_CASE("clustered lights: taken from the threshold's count of ranged lights on") {
        requireGlContext();
        const Scene scene = makeLitStreet(14); // 16 ranged with the spot and the wide light
        CHECK(renderFrame(scene, clusterSettings(16)).stats.clusteredLights);
        CHECK_FALSE(renderFrame(scene, clusterSettings(17)).stats.clusteredLights);
        CHECK_FALSE(renderFrame(scene, clusterSettings(0)).stats.clusteredLights);
        // The default threshold leaves a scene with a few lights on the full loop.
        CHECK_FALSE(
            renderFrame(makeLitStreet(2), clusterSettings(RenderSettings{}.clusteredLightThreshold))
                .stats.clusteredLights);
    }
}
