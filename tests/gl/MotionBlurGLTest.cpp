// Motion blur: what is blurred, along which direction, and what must stay bit-identical.

#include "BlurTestScene.h"
#include "GlTestContext.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;

RenderSettings blurSettings(bool enabled, VelocitySource source) {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = enabled;
    settings.motionBlur.source = source;
    settings.motionBlur.shutter = 1.0f;
    settings.motionBlur.samples = 16;
    settings.keepHdr = true; // blurred and unblurred frames read back the same way
    return settings;
}

bool identical(const BlurFrame& a, const BlurFrame& b) {
    return a.display.pixels == b.display.pixels && a.hdr.pixels == b.hdr.pixels;
}

// Pixels that differ by more than 4/255 in any channel, in bands around the box's vertical
// (left/right) and horizontal (top/bottom) edges, away from the corners.
struct EdgeChanges {
    int vertical = 0, horizontal = 0;
};

EdgeChanges edgeChanges(const RgbaImage8& a, const RgbaImage8& b, const BlurScene& s) {
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    const glm::dmat4 vp = view.projection(1.0) * view.view() * s.scene.worldMatrix(s.box);
    auto toPixel = [&](glm::dvec3 p) {
        glm::dvec4 c = vp * glm::dvec4(p, 1.0);
        return glm::dvec2((c.x / c.w * 0.5 + 0.5) * kSize, (0.5 - c.y / c.w * 0.5) * kSize);
    };
    const glm::dvec2 lo = toPixel({-0.5, 0.5, 0.5}), hi = toPixel({0.5, -0.5, 0.5});
    EdgeChanges changes;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            int difference = 0;
            for (int k = 0; k < 3; ++k)
                difference =
                    std::max(difference, std::abs(int(a.at(x, y)[k]) - int(b.at(x, y)[k])));
            if (difference <= 4)
                continue;
            const double cx = x + 0.5, cy = y + 0.5;
            const bool midRows =
                cy > lo.y + (hi.y - lo.y) * 0.25 && cy < hi.y - (hi.y - lo.y) * 0.25;
            const bool midColumns =
                cx > lo.x + (hi.x - lo.x) * 0.25 && cx < hi.x - (hi.x - lo.x) * 0.25;
            if (midRows && (std::abs(cx - lo.x) < 6 || std::abs(cx - hi.x) < 6))
                ++changes.vertical;
            if (midColumns && (std::abs(cy - lo.y) < 6 || std::abs(cy - hi.y) < 6))
                ++changes.horizontal;
        }
    }
    return changes;
}

void moveBox(BlurScene& s, double x) {
    Transform t;
    t.translation = glm::dvec3(x, 0.0, 0.0);
    s.scene.setTransform(s.box, t);
}

void moveCamera(BlurScene& s, double x) {
    s.scene.setMatrix(s.camera,
                      glm::inverse(glm::lookAt(glm::dvec3(x, 0.0, 5.0), glm::dvec3(x, 0.0, 0.0),
                                               glm::dvec3(0.0, 1.0, 0.0))));
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("motion blur: a static scene is bit-identical to blur off, in both modes") {
        requireGlContext();
        BlurScene s = makeBlurScene();
        s.scene.update(0.0);
        s.scene.update(1.0 / 30.0);
        Renderer renderer;
        const BlurFrame off =
            renderBlurFrame(renderer, s, blurSettings(false, VelocitySource::Object));
        CHECK(identical(off,
                        renderBlurFrame(renderer, s, blurSettings(true, VelocitySource::Object))));
        CHECK(identical(off,
                        renderBlurFrame(renderer, s, blurSettings(true, VelocitySource::Camera))));
    }

    TEST_CASE("motion blur: a translating object blurs along its motion in object mode only") {
        requireGlContext();
        BlurScene s = makeBlurScene();
        moveBox(s, 0.0);
        s.scene.update(0.0);
        moveBox(s, 0.3);
        s.scene.update(1.0 / 30.0);
        Renderer renderer;
        const BlurFrame off =
            renderBlurFrame(renderer, s, blurSettings(false, VelocitySource::Object));

        // The velocity target holds the box's exact screen motion: (NDC now - NDC before) / 2.
        const CameraView view = CameraView::fromNode(s.scene, s.camera);
        const glm::dmat4 vp = view.projection(1.0) * view.view();
        const glm::dvec3 front(0.0, 0.0, 0.5); // the front face's centre in model space
        const glm::dvec4 now = vp * s.scene.worldMatrix(s.box) * glm::dvec4(front, 1.0);
        const glm::dvec4 before = vp * s.scene.previousWorldMatrix(s.box) * glm::dvec4(front, 1.0);
        const double expected = (now.x / now.w - before.x / before.w) * 0.5;
        const RgbaImageF velocity = renderer.readVelocity();
        const float* centre = velocity.at(kSize / 2 + int(expected * kSize / 2), kSize / 2);
        CHECK(centre[0] == doctest::Approx(expected).epsilon(0.01));
        CHECK(std::abs(centre[1]) < 1e-4);
        CHECK(velocity.at(2, 2)[0] == 0.0f); // the wall does not move

        const BlurFrame object =
            renderBlurFrame(renderer, s, blurSettings(true, VelocitySource::Object));
        const EdgeChanges objectChanges = edgeChanges(off.display, object.display, s);
        MESSAGE("object mode: " << objectChanges.vertical
                                << " changed pixels at the vertical edges, "
                                << objectChanges.horizontal << " at the horizontal edges");
        CHECK(objectChanges.vertical > 40);
        CHECK(objectChanges.horizontal == 0);

        // The source's depth reconstruction sees a still camera: no blur at all.
        const BlurFrame camera =
            renderBlurFrame(renderer, s, blurSettings(true, VelocitySource::Camera));
        CHECK(identical(off, camera));
    }

    TEST_CASE("motion blur: a camera pan over a static scene blurs in both modes") {
        requireGlContext();
        BlurScene s = makeBlurScene();
        moveCamera(s, 0.0);
        s.scene.update(0.0);
        moveCamera(s, -0.3);
        s.scene.update(1.0 / 30.0);
        Renderer renderer;
        const BlurFrame off =
            renderBlurFrame(renderer, s, blurSettings(false, VelocitySource::Object));
        for (VelocitySource source : {VelocitySource::Object, VelocitySource::Camera}) {
            CAPTURE(std::string(toString(source)));
            const BlurFrame blurred = renderBlurFrame(renderer, s, blurSettings(true, source));
            const EdgeChanges changes = edgeChanges(off.display, blurred.display, s);
            MESSAGE(std::string(toString(source)) << " mode: " << changes.vertical << " vertical, "
                                                  << changes.horizontal << " horizontal");
            CHECK(changes.vertical > 40);
            CHECK(changes.horizontal == 0);
        }
    }

    TEST_CASE("motion blur: the first frame and a history reset are not blurred") {
        requireGlContext();
        BlurScene s = makeBlurScene();
        moveBox(s, 0.3);
        s.scene.update(0.0); // first update: previous = current
        Renderer renderer;
        const BlurFrame off =
            renderBlurFrame(renderer, s, blurSettings(false, VelocitySource::Object));
        CHECK(identical(off,
                        renderBlurFrame(renderer, s, blurSettings(true, VelocitySource::Object))));

        // Move, then reset the history as a camera cut would: again nothing blurs.
        moveBox(s, 0.0);
        moveCamera(s, 0.5);
        s.scene.resetHistory();
        s.scene.update(1.0 / 30.0);
        const BlurFrame cutOff =
            renderBlurFrame(renderer, s, blurSettings(false, VelocitySource::Object));
        for (VelocitySource source : {VelocitySource::Object, VelocitySource::Camera})
            CHECK(identical(cutOff, renderBlurFrame(renderer, s, blurSettings(true, source))));
    }

    TEST_CASE("motion blur: the blur length is clamped to the maximum in pixels") {
        requireGlContext();
        BlurScene s = makeBlurScene();
        moveBox(s, 0.0);
        s.scene.update(0.0);
        moveBox(s, 0.3);
        s.scene.update(1.0 / 30.0);
        Renderer renderer;
        const BlurFrame off =
            renderBlurFrame(renderer, s, blurSettings(false, VelocitySource::Object));
        RenderSettings clamped = blurSettings(true, VelocitySource::Object);
        clamped.motionBlur.maxBlurPixels = 1.0f; // every tap within half a pixel of the centre
        const BlurFrame blurred = renderBlurFrame(renderer, s, clamped);
        const EdgeChanges full = edgeChanges(
            off.display,
            renderBlurFrame(renderer, s, blurSettings(true, VelocitySource::Object)).display, s);
        const EdgeChanges limited = edgeChanges(off.display, blurred.display, s);
        // Full blur: about 4.5 pixels inside each edge change; clamped to 1 pixel: one column.
        CHECK(limited.vertical > 0);
        CHECK(limited.vertical * 3 <= full.vertical);
    }

} // TEST_SUITE
