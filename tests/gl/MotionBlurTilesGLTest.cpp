// Motion-blur cost controls: per-pixel tap counts (MotionBlurSettings::tapsPerPixel) stay within
// a measured bound of the fixed count, and neither tile classification (tileSize) nor the blur
// gathered inside the display pass (fuseWithDisplay) changes a pixel.

#include "BlurTestScene.h"
#include "GlTestContext.h"
#include "ImageDifference.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;

// makeBlurScene() with the box moving `shift` along x between the two frames (about 9 pixels
// of blur per 0.3 with the full shutter).
BlurScene makeMovingBoxScene(double shift) {
    BlurScene s = makeBlurScene();
    s.scene.update(0.0);
    Transform moved;
    moved.translation = glm::dvec3(shift, 0.0, 0.0);
    s.scene.setTransform(s.box, moved);
    s.scene.update(1.0 / 30.0);
    return s;
}

// The same scene with the box still and the camera moving `shift` along x instead.
BlurScene makeMovingCameraScene(double shift) {
    BlurScene s = makeMovingBoxScene(0.0);
    Transform moved;
    moved.translation = glm::dvec3(shift, 0.0, 5.0);
    s.scene.setTransform(s.camera, moved);
    s.scene.update(2.0 / 30.0);
    return s;
}

RenderSettings blurSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.motionBlur.shutter = 1.0f;
    settings.motionBlur.samples = 16;
    settings.motionBlur.tapsPerPixel = 0.0f;
    settings.motionBlur.tileSize = 0;
    settings.keepHdr = true; // blurred and unblurred frames read back the same way
    return settings;
}

// A fresh renderer per frame: no history or cached state carries over between settings.
BlurFrame renderFrame(const BlurScene& s, const RenderSettings& settings) {
    Renderer renderer;
    return renderBlurFrame(renderer, s, settings);
}

RgbaImageF render(const BlurScene& s, const RenderSettings& settings) {
    return renderFrame(s, settings).hdr;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE(
        "motion blur tiles: every pixel equals the untiled blur, still scenes equal no blur") {
        requireGlContext();
        const BlurScene moving = makeMovingBoxScene(0.3);
        const RgbaImageF untiled = render(moving, blurSettings());
        RenderSettings off = blurSettings();
        off.motionBlur.enabled = false;
        const ImageComparison blurred = imageDifference(untiled, render(moving, off));
        REQUIRE(blurred.pixelsOverThreshold > 200); // the box's edges blur
        for (int tile : {16, 7, 128, 256}) {        // 7 leaves partial tiles at the right and top
            CAPTURE(tile);
            RenderSettings tiled = blurSettings();
            tiled.motionBlur.tileSize = tile;
            CHECK(render(moving, tiled).pixels == untiled.pixels);
            tiled.motionBlur.tapsPerPixel = 1.0f;
            RenderSettings adaptive = blurSettings();
            adaptive.motionBlur.tapsPerPixel = 1.0f;
            CHECK(render(moving, tiled).pixels == render(moving, adaptive).pixels);
        }
        const BlurScene still = makeMovingBoxScene(0.0);
        RenderSettings tiled = blurSettings();
        tiled.motionBlur.tileSize = 16;
        CHECK(render(still, tiled).pixels == render(still, off).pixels);
    }

    TEST_CASE("the blur gathered inside the display pass gives the separate pass's image") {
        requireGlContext();
        RenderSettings off = blurSettings();
        off.motionBlur.enabled = false;
        struct Case {
            std::string name;
            BlurScene scene;
        };
        Case cases[] = {{"moving box", makeMovingBoxScene(0.3)},
                        {"moving camera", makeMovingCameraScene(0.2)}};
        for (Case& c : cases) {
            for (int tile : {0, 16, 7}) {
                CAPTURE(c.name);
                CAPTURE(tile);
                RenderSettings separate = blurSettings();
                separate.motionBlur.tileSize = tile;
                separate.motionBlur.fuseWithDisplay = false;
                RenderSettings fused = separate;
                fused.motionBlur.fuseWithDisplay = true;
                const BlurFrame a = renderFrame(c.scene, separate);
                const BlurFrame b = renderFrame(c.scene, fused);
                // readHdr() after a fused keepHdr frame reads the blurred colour that draw also
                // wrote: bit for bit the separate pass's.
                CHECK(b.hdr.pixels == a.hdr.pixels);
                // The display: the separate pass rounds the blurred colour to 16-bit float
                // before tone mapping, the fused one does not, so 8-bit values may differ by 1.
                // A blur over a flat region returns its colour up to float rounding, which the
                // separate pass's 16-bit target absorbs and the fused pass may not.
                int largest = 0, differing = 0, blurred = 0;
                const RgbaImage8 unblurred = renderFrame(c.scene, off).display;
                for (size_t i = 0; i < a.display.pixels.size(); ++i) {
                    const int delta = std::abs(int(a.display.pixels[i]) - b.display.pixels[i]);
                    largest = std::max(largest, delta);
                    differing += delta > 0 ? 1 : 0;
                    blurred += b.display.pixels[i] != unblurred.pixels[i] ? 1 : 0;
                }
                MESSAGE(c.name << ", tiles " << tile << ": " << differing
                               << " display channels differ by at most " << largest << "; "
                               << blurred << " channels differ from the unblurred display");
                CHECK(largest <= 1);
                CHECK(blurred > 300); // the scene does blur
            }
        }
    }

    TEST_CASE("keepHdr: the fused blur also writes the separate pass's HDR colour, and the "
              "same display") {
        requireGlContext();
        const BlurScene moving = makeMovingBoxScene(0.3);
        for (int tile : {0, 16, 7}) {
            CAPTURE(tile);
            RenderSettings separate = blurSettings();
            separate.motionBlur.tileSize = tile;
            separate.motionBlur.fuseWithDisplay = false;
            RenderSettings fused = separate;
            fused.motionBlur.fuseWithDisplay = true;
            RenderSettings fusedWithoutHdr = fused;
            fusedWithoutHdr.keepHdr = false;

            Renderer renderer;
            renderer.render(moving.scene, moving.camera, fused);
            const Renderer& afterFused = renderer; // readHdr() is const: it runs nothing
            const RgbaImageF fusedHdr = afterFused.readHdr();
            const RgbaImage8 fusedDisplay = afterFused.readDisplay();
            CHECK(afterFused.readHdr().pixels == fusedHdr.pixels); // a second read: the same

            renderer.render(moving.scene, moving.camera, fusedWithoutHdr);
            // The second colour output leaves the display image exactly as it was.
            CHECK(renderer.readDisplay().pixels == fusedDisplay.pixels);
            CHECK_THROWS_WITH_AS(
                renderer.readHdr(),
                "Renderer::readHdr(): the last frame's motion blur went straight into the display "
                "target (MotionBlurSettings::fuseWithDisplay), so it has no blurred HDR image; "
                "render it with RenderSettings::keepHdr",
                std::logic_error);
            // The unblurred colour and the velocity are still there.
            CHECK(renderer.readUnblurredHdr().pixels.size() == fusedHdr.pixels.size());

            renderer.render(moving.scene, moving.camera, separate);
            const RgbaImageF separateHdr = renderer.readHdr();
            CHECK(separateHdr.pixels == fusedHdr.pixels);
            // The scene does blur: the HDR colour is not the unblurred one.
            CHECK(imageDifference(separateHdr, renderer.readUnblurredHdr()).pixelsOverThreshold >
                  100);
        }
    }

    TEST_CASE("the fused blur leaves a still frame's display exactly unblurred") {
        requireGlContext();
        const BlurScene still = makeMovingBoxScene(0.0);
        RenderSettings off = blurSettings();
        off.motionBlur.enabled = false;
        for (int tile : {0, 16}) {
            CAPTURE(tile);
            RenderSettings fused = blurSettings();
            fused.skipUnneededWork = false; // run the blur although nothing moves
            fused.motionBlur.tileSize = tile;
            CHECK(renderFrame(still, fused).display.pixels ==
                  renderFrame(still, off).display.pixels);
        }
    }

    TEST_CASE("adaptive blur taps stay within a measured bound of the fixed count") {
        requireGlContext();
        const BlurScene moving = makeMovingBoxScene(0.3);
        const RgbaImageF fixed = render(moving, blurSettings());
        RenderSettings off = blurSettings();
        off.motionBlur.enabled = false;
        const RgbaImageF unblurred = render(moving, off);
        double previousRms = 1e9;
        for (float taps : {0.25f, 0.5f, 1.0f}) {
            CAPTURE(taps);
            RenderSettings adaptive = blurSettings();
            adaptive.motionBlur.tapsPerPixel = taps;
            const RgbaImageF image = render(moving, adaptive);
            const ImageComparison d = imageDifference(image, fixed);
            MESSAGE(taps << " taps per pixel against 16 taps: " << d.pixelsOverThreshold
                         << " pixels differ, max " << d.maxDifference << ", rms " << d.rmse);
            // Still pixels (the wall away from the box) are untouched either way.
            CHECK(image.at(4, 4)[0] == unblurred.at(4, 4)[0]);
            CHECK(image.at(kSize - 4, kSize / 2)[2] == unblurred.at(kSize - 4, kSize / 2)[2]);
            // Fewer taps along the same blur: the mean moves by less than the edge contrast.
            CHECK(d.rmse < previousRms); // more taps per pixel, closer to the 16-tap blur
            previousRms = d.rmse;
            // Measured at 1 tap per pixel (10 taps instead of 16 on a 9-pixel blur): max 0.0032,
            // rms 0.00022 of a 0.8 grey edge.
            if (taps >= 1.0f) {
                CHECK(d.maxDifference < 0.01);
                CHECK(d.rmse < 0.001);
            }
        }
    }

} // TEST_SUITE
