// View-frustum culling (RenderSettings::frustumCulling): the main pass leaves out exactly the
// primitives whose bounds lie outside the camera's clip volume, and the frame's colour, velocity
// and display images are the same bit for bit with culling on and off, including the shadow of
// a caster outside the view, a box that left the view since the last frame (motion blur) and
// a blended box outside the view.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "render/core/ViewFrustum.h"

#include "scenegraph/Camera.h"

#include <doctest/doctest.h>

#include <cstring>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 96;

struct CullScene {
    Scene scene;
    NodeId camera, mover, highCaster;
};

// Camera at (0, 2, 6) looking at (0, 0.5, 0), 0.9 rad vertical field of view, square image:
// the frustum's half angle is 0.45 rad either way, so at the origin (6.2 away) the view is
// about 3 units wide on each side.
CullScene makeCullScene(bool withHighCaster) {
    CullScene s;
    SceneBuilder builder;
    const MaterialId grey = builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f}));
    const MaterialId orange = builder.addMaterial(matteMaterial({0.8f, 0.5f, 0.3f}));
    Material glass = matteMaterial({0.3f, 0.5f, 0.9f});
    glass.alphaMode = AlphaMode::Blend;
    glass.baseColorFactor.a = 0.5f;
    const MaterialId blended = builder.addMaterial(glass);
    const Primitive box = makeBox(glm::vec3(0.5f));
    builder.addMesh(makePlane(6.0f), grey, glm::dvec3(0.0));           // visible
    builder.addMesh(box, orange, glm::dvec3(0.0, 0.5, 0.0));           // visible
    builder.addMesh(box, orange, glm::dvec3(3.2, 0.5, 0.0));           // across the right edge
    builder.addMesh(box, orange, glm::dvec3(0.0, 0.5, 12.0));          // behind the camera
    builder.addMesh(box, orange, glm::dvec3(20.0, 0.5, 0.0));          // far to the right
    builder.addMesh(box, blended, glm::dvec3(-20.0, 0.5, 0.0));        // blended, far to the left
    s.mover = builder.addMesh(box, orange, glm::dvec3(0.5, 0.5, 1.5)); // leaves the view
    // Above the view's top edge (about y = 3.5 at z = -1); the sun throws its shadow onto the
    // visible floor.
    if (withHighCaster)
        s.highCaster = builder.addMesh(box, orange, glm::dvec3(0.0, 6.0, -1.0), glm::dvec3(2.0));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 2.0f;
    builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.3, -1.0, -0.2)));
    Camera camera;
    camera.yfov = 0.9;
    camera.znear = 0.1;
    camera.zfar = 50.0;
    s.camera = builder.addCamera(camera, glm::dvec3(0.0, 2.0, 6.0), glm::dvec3(0.0, 0.5, 0.0));
    s.scene = builder.finish();
    s.scene.update(0.0);
    // The mover jumps out of the view: last frame it was in it.
    Transform moved;
    moved.translation = glm::dvec3(25.0, 0.5, 1.5);
    s.scene.setTransform(s.mover, moved);
    s.scene.update(0.0);
    return s;
}

RenderSettings cullSettings(bool culling) {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.motionBlur.shutter = 1.0f;
    settings.frustumCulling = culling;
    settings.keepHdr = true; // renderFrame() reads the blurred HDR colour
    return settings;
}

struct Frame {
    FrameStats stats;
    RgbaImage8 display;
    RgbaImageF hdr, unblurred, velocity;
};

Frame renderFrame(const Scene& scene, NodeId camera, const RenderSettings& settings) {
    Renderer renderer;
    Frame frame;
    frame.stats = renderer.render(scene, camera, settings);
    frame.display = renderer.readDisplay();
    frame.hdr = renderer.readHdr();
    frame.unblurred = renderer.readUnblurredHdr();
    frame.velocity = renderer.readVelocity();
    return frame;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("culling: the main pass draws only what the view frustum holds, same image") {
        requireGlContext();
        const CullScene s = makeCullScene(true);
        const Frame on = renderFrame(s.scene, s.camera, cullSettings(true));
        const Frame off = renderFrame(s.scene, s.camera, cullSettings(false));
        // Eight items: floor, centre box and edge box are in view; the boxes behind, right, left
        // (blended), the mover and the high caster are not.
        CHECK(off.stats.drawCount == 8);
        CHECK(on.stats.drawCount == 8);
        CHECK(off.stats.mainDraws == 8);
        CHECK(off.stats.outOfView == 0);
        CHECK(on.stats.mainDraws == 3);
        CHECK(on.stats.outOfView == 5);
        // The shadow pass keeps every caster.
        CHECK(on.stats.shadowDraws == off.stats.shadowDraws);
        CHECK(on.stats.blurRan);
        CHECK(off.stats.blurRan);
        CHECK(on.display.pixels == off.display.pixels);
        CHECK(sameBits(on.unblurred.pixels, off.unblurred.pixels));
        CHECK(sameBits(on.hdr.pixels, off.hdr.pixels));
        CHECK(sameBits(on.velocity.pixels, off.velocity.pixels));
        dumpImage("culling-on", on.display);
    }

    TEST_CASE("culling: a caster outside the view still throws its shadow into it") {
        requireGlContext();
        const Frame with =
            renderFrame(makeCullScene(true).scene, makeCullScene(true).camera, cullSettings(true));
        const CullScene without = makeCullScene(false);
        const Frame none = renderFrame(without.scene, without.camera, cullSettings(true));
        // The same main-pass draws (the caster is culled), but its shadow darkens the floor.
        CHECK(with.stats.mainDraws == none.stats.mainDraws);
        size_t darker = 0;
        for (size_t i = 0; i < with.display.pixels.size(); i += 4)
            darker += with.display.pixels[i + 1] + 8 < none.display.pixels[i + 1] ? 1 : 0;
        CHECK(darker > 50);
    }
}

TEST_SUITE("render_core") {

    TEST_CASE("culling: view frustum planes against boxes (perspective, reversed-Z, offsets)") {
        for (bool reversed : {false, true}) {
            CAPTURE(reversed);
            Camera camera;
            camera.yfov = 0.9;
            camera.znear = 0.5;
            camera.zfar = 20.0;
            FrameContext frame;
            frame.reversedZ = reversed;
            // Far from the origin: the planes are camera-relative.
            frame.cameraPosition = glm::dvec3(1e7, 0.0, -3e6);
            frame.view =
                glm::lookAt(frame.cameraPosition, frame.cameraPosition + glm::dvec3(0.0, 0.0, -1.0),
                            glm::dvec3(0.0, 1.0, 0.0));
            frame.projection = reversed ? camera.reversedZProjection(1.0) : camera.projection(1.0);
            const ViewFrustum frustum(frame);
            auto boxAt = [&](glm::dvec3 centre, double half) {
                Aabb box;
                box.min = frame.cameraPosition + centre - half;
                box.max = frame.cameraPosition + centre + half;
                return frustum.outside(box);
            };
            // Half width at distance 10; a box of half size 0.5 reaches 10.5, where the view is
            // 0.24 wider.
            const double edge = 10.0 * std::tan(0.45);
            CHECK_FALSE(boxAt({0.0, 0.0, -10.0}, 0.5));
            CHECK(boxAt({0.0, 0.0, 10.0}, 0.5));               // behind
            CHECK(boxAt({0.0, 0.0, -0.2}, 0.1));               // before the near plane
            CHECK(boxAt({0.0, 0.0, -21.0}, 0.5));              // past the far plane
            CHECK_FALSE(boxAt({0.0, 0.0, -20.3}, 0.5));        // across the far plane
            CHECK(boxAt({edge + 0.8, 0.0, -10.0}, 0.5));       // just right of the edge
            CHECK_FALSE(boxAt({edge + 0.4, 0.0, -10.0}, 0.5)); // across it
            CHECK(boxAt({0.0, -edge - 0.8, -10.0}, 0.5));      // below
            CHECK_FALSE(boxAt({0.0, edge + 0.4, -10.0}, 0.5)); // across the top
            CHECK_FALSE(frustum.outside(Aabb{}));              // no bounds: never culled
        }
    }
}
