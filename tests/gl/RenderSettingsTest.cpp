// RenderSettings ranges (no context needed) and the renderer refusing bad settings.

#include "GlTestContext.h"

#include "render/core/RenderSettings.h"

#include <doctest/doctest.h>

#include <stdexcept>

using namespace penumbra;

TEST_SUITE("render_core") {

    TEST_CASE("RenderSettings: defaults are valid and each range names the bad value") {
        CHECK(RenderSettings{}.validate() == "");
        RenderSettings s;
        s.shadows.mapSize = 0;
        CHECK(s.validate() == "shadows.mapSize = 0 is outside 1..8192");
        s = {};
        s.motionBlur.samples = 65;
        CHECK(s.validate() == "motionBlur.samples = 65 is outside 1..64");
        s = {};
        s.motionBlur.shutter = 1.5f;
        CHECK(s.validate() == "motionBlur.shutter = 1.5 is outside 0..1");
        s = {};
        s.shadows.mapSizePerLight = {0, 9000};
        CHECK(s.validate() == "shadows.mapSizePerLight[i] = 9000 is outside 1..8192");
        s = {};
        s.width = 0;
        CHECK(s.validate() == "width = 0 is outside 1..16384");
        s = {};
        s.ambient = glm::vec3(-1.0f);
        CHECK(s.validate() == "ambient must not be negative");
    }

    TEST_CASE("RenderSettings: per-light map sizes fall back to the global size") {
        ShadowSettings s;
        s.mapSize = 512;
        s.mapSizePerLight = {0, 2048};
        CHECK(s.mapSizeFor(0) == 512);
        CHECK(s.mapSizeFor(1) == 2048);
        CHECK(s.mapSizeFor(7) == 512);
    }

} // TEST_SUITE

TEST_SUITE("gl") {

    TEST_CASE("the renderer refuses settings out of range with the reason") {
        test::requireGlContext();
        Scene scene;
        REQUIRE(scene.finalize() == "");
        scene.update(0.0);
        RenderSettings settings;
        settings.motionBlur.samples = 0;
        Renderer renderer;
        CHECK_THROWS_WITH_AS(renderer.render(scene, CameraView{}, settings),
                             "Renderer::render(): motionBlur.samples = 0 is outside 1..64",
                             std::invalid_argument);
    }

} // TEST_SUITE

TEST_SUITE("render_core") {

    TEST_CASE("RenderSettings: blur tap density and tile size are 0 (off) or in range") {
        RenderSettings s;
        s.motionBlur.tapsPerPixel = 0.0f;
        s.motionBlur.tileSize = 0;
        CHECK(s.validate() == "");
        s.motionBlur.tapsPerPixel = 0.1f;
        CHECK(s.validate() == "motionBlur.tapsPerPixel = 0.1 is outside 0.25..16");
        s = {};
        s.motionBlur.tileSize = 2;
        CHECK(s.validate() == "motionBlur.tileSize = 2 is outside 4..256");
        s.motionBlur.tileSize = 257;
        CHECK(s.validate() == "motionBlur.tileSize = 257 is outside 4..256");
    }

} // TEST_SUITE
