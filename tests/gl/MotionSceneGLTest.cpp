// The benchmark's motion scene (buildMotionScene(), without the sample models) really moves: its
// camera pan shifts static pixels by the distance the pan's angle gives, other pixels move
// further, and the blur's sample count decides how close the frame comes to the accumulated
// reference (the figure the blur knobs are chosen by, docs/benchmark.md).

#include "GlTestContext.h"

#include "render/AccumulationReference.h"
#include "render/benchmark/BenchmarkScenes.h"
#include "render/reference/ErrorMetrics.h"
#include "render/sequence/CameraSource.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr double kTime = 1.3; // the benchmark's evaluated frame
constexpr double kFrame = 1.0 / 30.0;

struct MotionFrame {
    Scene scene;
    CameraSource camera = CameraSource::framing();
    CameraView view;
};

MotionFrame motionFrame(double aspect) {
    std::string error;
    std::optional<Scene> scene = buildMotionScene({}, error);
    REQUIRE_MESSAGE(scene, error);
    MotionFrame frame;
    frame.scene = std::move(*scene);
    frame.camera = CameraSource::fromNode(frame.scene.cameraNodes().front());
    frame.scene.resetHistory();
    frame.scene.update(kTime - kFrame);
    frame.scene.update(kTime);
    frame.view = frame.camera.viewAt(frame.scene, kTime, kFrame, aspect);
    return frame;
}

RenderSettings smallFrame(int width, int height) {
    RenderSettings settings;
    settings.width = width;
    settings.height = height;
    settings.shadows.enabled = false; // the blur's error, not the shadows', and faster
    settings.keepHdr = true;
    return settings;
}

} // namespace

TEST_SUITE("gl") {
    TEST_CASE("the motion scene's pan moves static pixels by f tan(omega dt), other pixels more") {
        requireGlContext();
        const int width = 320, height = 180;
        MotionFrame frame = motionFrame(double(width) / height);
        Renderer renderer;
        renderer.render(frame.scene, frame.view, smallFrame(width, height));
        const RgbaImageF velocity = renderer.readVelocity();
        dumpImage("motion-scene", renderer.readDisplay());

        // A camera turning about its vertical axis by a moves every point on the image's centre
        // column sideways by f tan(a), whatever its depth: f = (height / 2) / tan(yfov / 2).
        const double f = 0.5 * height / std::tan(0.4);
        const double pan = f * std::tan(1.5 * kFrame); // 10.67 pixels
        // The bottom rows of the centre column see the floor 3.8 m ahead, short of the dolly box.
        for (int y : {height - 1, height - 4}) {
            const float* v = velocity.at(width / 2, y);
            CAPTURE(y);
            CHECK(std::abs(double(v[0]) * width) == doctest::Approx(pan).epsilon(0.01));
            CHECK(std::abs(double(v[1]) * height) < 0.25);
        }
        // Most pixels showing geometry move at least about as far as the pan (the faces of the
        // spinning boxes may turn against it: 16% here); some further.
        // The sky above the walls (no ceiling: the sun) is the black clear colour, still.
        const RgbaImageF colour = renderer.readUnblurredHdr();
        double longest = 0.0;
        int geometry = 0, slow = 0;
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x) {
                const float* c = colour.at(x, y);
                if (c[0] + c[1] + c[2] == 0.0f)
                    continue;
                ++geometry;
                const float* v = velocity.at(x, y);
                const double pixels = std::hypot(double(v[0]) * width, double(v[1]) * height);
                longest = std::max(longest, pixels);
                slow += pixels < 0.9 * pan ? 1 : 0;
            }
        CAPTURE(geometry);
        CAPTURE(slow);
        CAPTURE(longest);
        CHECK(geometry > width * height * 3 / 4);
        CHECK(slow < geometry / 4);
        CHECK(longest > 1.5 * pan);
    }

    TEST_CASE("the motion scene's blur: unblurred far from the accumulated frame, more samples "
              "closer") {
        requireGlContext();
        const int width = 320, height = 180; // the pan blurs by 5.3 pixels
        MotionFrame frame = motionFrame(double(width) / height);
        Renderer renderer;
        RenderSettings settings = smallFrame(width, height);
        settings.motionBlur.tapsPerPixel = 0.0f; // every moving pixel takes `samples` taps
        settings.motionBlur.tileSize = 0;
        const CameraAtTime cameraAt = [&](const Scene& scene, double time) {
            return frame.camera.viewAt(scene, time, kFrame, double(width) / height);
        };
        const RgbaImageF reference = renderAccumulationReference(renderer, frame.scene, cameraAt,
                                                                 settings, kTime, kFrame, 32);
        auto psnrOf = [&](bool blur, int samples) {
            RenderSettings s = settings;
            s.motionBlur.enabled = blur;
            s.motionBlur.samples = samples;
            renderer.render(frame.scene, frame.view, s);
            return displayPsnr(renderer.readHdr(), reference, s.exposure, s.toneMapping);
        };
        const double unblurred = psnrOf(false, 1), two = psnrOf(true, 2),
                     sixteen = psnrOf(true, 16);
        CAPTURE(unblurred);
        CAPTURE(two);
        CAPTURE(sixteen);
        CHECK(unblurred < 30.0);
        CHECK(two > unblurred + 1.0);
        CHECK(sixteen > two + 1.0);
    }
}
