// The benchmark's frame timing (render/benchmark/FrameMeasurement): one setup timed alone, and two
// timed frame by frame interleaved, each with its own renderer, with per-pair ratios.

#include "GlTestContext.h"

#include "render/benchmark/BenchmarkScenes.h"
#include "render/benchmark/FrameMeasurement.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

RenderSettings tinySettings() {
    RenderSettings settings;
    settings.width = 64;
    settings.height = 36;
    settings.motionBlur.enabled = false;
    settings.clusteredLightThreshold = 1;
    return settings;
}

Scene smallCity(size_t lights) {
    CitySceneOptions options;
    options.buildings = 100;
    options.lights = lights;
    options.aspect = 64.0 / 36.0;
    return buildCityScene(options);
}

MeasureOptions fewFrames() {
    MeasureOptions options;
    options.warmupFrames = 1;
    options.frames = 5;
    options.moving = false;
    return options;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("frame measurement: every timed frame is counted, warm-up frames are not") {
        requireGlContext();
        Renderer renderer;
        Scene scene = smallCity(16);
        const CameraSource camera = CameraSource::fromNode(scene.cameraNodes().front());
        const Measurement m = measureFrames(renderer, scene, camera, tinySettings(), fewFrames());
        CHECK(m.wall.count == 5);
        CHECK(m.passTime("main").count == 5);
        CHECK(m.passTime("main").median > 0.0);
        CHECK(m.lastFrame.lightCount == 17); // 16 street lights and the sun
        CHECK(m.lastFrame.clusteredLights);
    }

    TEST_CASE("paired frame measurement: two cities timed interleaved, a ratio per frame pair") {
        requireGlContext();
        Renderer dark, lit;
        Scene noLights = smallCity(0);
        Scene lights = smallCity(16);
        const CameraSource darkCamera = CameraSource::fromNode(noLights.cameraNodes().front());
        const CameraSource litCamera = CameraSource::fromNode(lights.cameraNodes().front());
        const RenderSettings settings = tinySettings();
        const PairedMeasurement pair =
            measurePairedFrames({dark, noLights, darkCamera, settings},
                                {lit, lights, litCamera, settings}, fewFrames());
        // Each side rendered its own scene with its own renderer.
        CHECK(pair.first.lastFrame.lightCount == 1);
        CHECK(pair.second.lastFrame.lightCount == 17);
        CHECK(pair.first.wall.count == 5);
        CHECK(pair.second.wall.count == 5);
        CHECK(pair.mainRatio.count == 5);
        CHECK(pair.wallRatio.count == 5);
        // The ratio is taken per frame pair, from the frames each side timed: recomputed here
        // from the two sides' own frame times (the median of 5 is the third ratio in order; the
        // 10th percentile lies 0.4 of the way from the first to the second), it is the same
        // number. The arithmetic on a known cost ratio is BenchmarkPartsTest's "per-pair ratios".
        REQUIRE(pair.first.frames.main.size() == 5);
        REQUIRE(pair.second.frames.main.size() == 5);
        REQUIRE(pair.second.frames.wall.size() == 5);
        std::vector<double> main, wall;
        for (size_t i = 0; i < 5; ++i) {
            REQUIRE(pair.first.frames.main[i] > 0.0);
            main.push_back(pair.second.frames.main[i] / pair.first.frames.main[i]);
            wall.push_back(pair.second.frames.wall[i] / pair.first.frames.wall[i]);
        }
        std::sort(main.begin(), main.end());
        std::sort(wall.begin(), wall.end());
        CHECK(pair.mainRatio.median == doctest::Approx(main[2]));
        CHECK(pair.mainRatio.p10 == doctest::Approx(main[0] + 0.4 * (main[1] - main[0])));
        CHECK(pair.mainRatio.p90 == doctest::Approx(main[3] + 0.6 * (main[4] - main[3])));
        CHECK(pair.wallRatio.median == doctest::Approx(wall[2]));
        // Each side's spread summarises its own frames (the median of 5: the third in order).
        std::vector<double> firstMain = pair.first.frames.main;
        std::sort(firstMain.begin(), firstMain.end());
        CHECK(pair.first.passTime("main").median == doctest::Approx(firstMain[2]));
    }

    TEST_CASE("paired frame measurement refuses two setups on one renderer") {
        requireGlContext();
        Renderer renderer;
        Scene scene = smallCity(0);
        const CameraSource camera = CameraSource::fromNode(scene.cameraNodes().front());
        const RenderSettings settings = tinySettings();
        CHECK_THROWS_WITH_AS(
            measurePairedFrames({renderer, scene, camera, settings},
                                {renderer, scene, camera, settings}, fewFrames()),
            "measurePairedFrames(): the two setups share one Renderer; give each its own (a "
            "renderer holds one scene's GPU copy)",
            std::invalid_argument);
    }
}
