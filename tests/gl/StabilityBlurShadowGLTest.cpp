// Numerical stability of shadows and motion blur (docs/stability.md): shadow maps of 1 and 8192
// texels, grazing light (acne and peter-panning per bias setting), zero frame interval, a
// velocity of thousands of pixels, a camera cut, a zoom, and a node that appears.

#include "GlTestContext.h"
#include "StabilityHelpers.h"
#include "TestScenes.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr float kWallHalf = 0.02f; // the box is a thin wall across the light: x in +-0.02

// A box standing on a plane under a directional light `elevation` radians above the horizon,
// shining along +X; an orthographic camera looks straight down: image x = world x in
// [-1, 3], image y = world z in [-2, 2] (top row at z = -2).
Scene grazingScene(double elevation, NodeId& cameraNode) {
    SceneBuilder builder;
    const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
    builder.addMesh(makePlane(6.0f), id, glm::dvec3(0.0));
    builder.addMesh(makeBox({kWallHalf, 0.1f, 0.25f}), id, glm::dvec3(0.0, 0.1, 0.0));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 100.0f;
    builder.addLight(
        sun, aimAlong(glm::dvec3(0.0), glm::dvec3(std::cos(elevation), -std::sin(elevation), 0.0)));
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 2.0;
    camera.znear = 1.0;
    camera.zfar = 10.0;
    cameraNode = builder.addCamera(camera, glm::dvec3(1.0, 5.0, 0.0), glm::dvec3(1.0, 0.0, 0.0),
                                   glm::dvec3(0.0, 0.0, -1.0));
    return builder.finish();
}

struct GrazingFigures {
    double acne = 0.0;        // fraction of open-plane pixels darkened by more than 10%
    double gapPixels = 0.0;   // from the box's far edge to the first shadowed pixel
    double shadowedRow = 0.0; // fraction of the centre row behind the box that is shadowed
};

constexpr int kGrazingSize = 128; // 32 px per world unit

GrazingFigures measureGrazing(Renderer& renderer, const ShadowSettings& shadows) {
    NodeId camera;
    Scene scene = grazingScene(glm::radians(1.0), camera);
    scene.update(0.0);
    RenderSettings settings = plainSettings(kGrazingSize, kGrazingSize);
    renderer.forgetScene();
    renderer.render(scene, camera, settings);
    const RgbaImageF unshadowed = renderer.readUnblurredHdr();
    settings.shadows = shadows;
    settings.shadows.enabled = true;
    renderer.render(scene, camera, settings);
    const RgbaImageF shadowed = renderer.readUnblurredHdr();
    REQUIRE(countNonFinite(shadowed) == 0);
    auto factor = [&](int x, int y) {
        const float lit = unshadowed.at(x, y)[0];
        return lit > 0.0f ? shadowed.at(x, y)[0] / lit : 1.0f;
    };
    const double pixelsPerUnit = kGrazingSize / 4.0;
    auto worldX = [&](int x) { return -1.0 + (x + 0.5) / pixelsPerUnit; };
    auto worldZ = [&](int y) { return -2.0 + (y + 0.5) / pixelsPerUnit; };
    GrazingFigures f;
    int open = 0, acne = 0;
    for (int y = 0; y < kGrazingSize; ++y)
        for (int x = 0; x < kGrazingSize; ++x) {
            if (std::abs(worldZ(y)) < 0.5) // the box and its shadow band
                continue;
            ++open;
            acne += factor(x, y) < 0.9f;
        }
    f.acne = double(acne) / open;
    // Centre row (z = 0): walk from the wall's far face along the light.
    const int row = kGrazingSize / 2;
    int first = -1, behind = 0, dark = 0;
    for (int x = 0; x < kGrazingSize; ++x) {
        if (worldX(x) <= kWallHalf)
            continue;
        ++behind;
        const bool inShadow = factor(x, row) < 0.5f;
        dark += inShadow;
        if (inShadow && first < 0)
            first = x;
    }
    f.gapPixels = first < 0 ? 1e9 : (worldX(first) - kWallHalf) * pixelsPerUnit - 0.5;
    f.shadowedRow = double(dark) / behind;
    return f;
}

// A camera looking down -Z at the XY plane from z = 5, orthographic, [-1, 1]^2.
NodeId addFrontCamera(SceneBuilder& builder) {
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 1.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    return builder.addCamera(camera, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
}

float maxSpeedPixels(const RgbaImageF& velocity) {
    float best = 0.0f;
    for (int y = 0; y < velocity.height; ++y)
        for (int x = 0; x < velocity.width; ++x) {
            const float* v = velocity.at(x, y);
            best = std::max(best, std::hypot(v[0] * velocity.width, v[1] * velocity.height));
        }
    return best;
}

void setTranslation(Scene& scene, NodeId node, const glm::dvec3& t) {
    Transform trs = scene.node(node).trs;
    trs.translation = t;
    scene.setTransform(node, trs);
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("stability: shadow maps of 1 and 8192 texels") {
        requireGlContext();
        NodeId camera;
        Scene scene = grazingScene(glm::radians(45.0), camera);
        scene.update(0.0);
        Renderer renderer;
        RenderSettings settings = plainSettings(64, 64);
        renderer.render(scene, camera, settings);
        const RgbaImageF unshadowed = renderer.readUnblurredHdr();
        settings.shadows.enabled = true;
        renderer.render(scene, camera, settings);
        const RgbaImageF reference = renderer.readUnblurredHdr(); // 1024
        // The wall's shadow at 45 degrees reaches from x = 0.02 to 0.22: (0.12, 0, 0) is in it,
        // (0.12, 0, 1) is not; image x = 16 (x + 1), y = 16 (z + 2).
        auto at = [](const RgbaImageF& image, double x, double z) {
            return image.at(int(16.0 * (x + 1.0)), int(16.0 * (z + 2.0)))[0];
        };
        REQUIRE(at(reference, 0.12, 0.0) < 0.1f * at(unshadowed, 0.12, 0.0));
        REQUIRE(at(reference, 0.12, 1.0) == doctest::Approx(at(unshadowed, 0.12, 1.0)));
        for (int size : {1, 8192}) {
            settings.shadows.mapSize = size;
            renderer.render(scene, camera, settings);
            const RgbaImageF image = renderer.readUnblurredHdr();
            INFO("map size " << size);
            CHECK(countNonFinite(image) == 0);
            // Sane: never brighter than unshadowed, never negative.
            bool bounded = true;
            for (size_t i = 0; i < image.pixels.size(); ++i)
                bounded = bounded && image.pixels[i] >= 0.0f &&
                          image.pixels[i] <= unshadowed.pixels[i] * 1.001f + 1e-6f;
            CHECK(bounded);
            if (size == 8192) {
                CHECK(at(image, 0.12, 0.0) < 0.1f * at(unshadowed, 0.12, 0.0));
                CHECK(at(image, 0.12, 1.0) == doctest::Approx(at(unshadowed, 0.12, 1.0)));
            }
        }
    }

    TEST_CASE("stability: grazing light 1 degree above a plane, acne and peter-panning per bias") {
        requireGlContext();
        Renderer renderer;
        struct Setting {
            const char* name;
            ShadowSettings shadows;
        };
        std::vector<Setting> cases;
        cases.push_back({"defaults", ShadowSettings{}});
        ShadowSettings none;
        none.constantBias = 0.0f;
        none.slopeBias = 0.0f;
        none.slopeBiasUnits = 0.0f;
        none.normalOffset = 0.0f;
        cases.push_back({"no bias", none});
        ShadowSettings source = none;
        source.constantBias = 0.005f;
        cases.push_back({"constant 0.005 only", source});
        ShadowSettings slope = none;
        slope.slopeBias = 1.5f;
        slope.slopeBiasUnits = 2.0f;
        cases.push_back({"slope 1.5/2 only", slope});
        ShadowSettings normal = none;
        normal.normalOffset = 1.0f;
        cases.push_back({"normal offset 1 only", normal});
        ShadowSettings heavy;
        heavy.normalOffset = 4.0f;
        cases.push_back({"defaults, normal offset 4", heavy});
        ShadowSettings far;
        far.constantBias = 0.02f;
        cases.push_back({"defaults, constant 0.02", far});
        std::printf("grazing light 1 deg, 1024 map, grid16, 128 px (32 px/unit): setting | acne %% "
                    "| peter-panning gap px | shadowed %% of the row behind the box\n");
        for (const Setting& c : cases) {
            const GrazingFigures f = measureGrazing(renderer, c.shadows);
            std::printf("%-26s %6.2f%% %7.1f %6.1f%%\n", c.name, f.acne * 100.0, f.gapPixels,
                        f.shadowedRow * 100.0);
            if (std::string(c.name) == "defaults") {
                CHECK(f.acne < 0.01);
                CHECK(f.gapPixels <= 2.0);
                CHECK(f.shadowedRow > 0.9); // the 11.5-unit shadow covers the rest of the row
            }
            if (std::string(c.name) == "no bias")
                CHECK(f.acne > 0.05); // the measurement sees acne where there is some
        }
    }

    TEST_CASE("stability: a zero frame interval gives zero velocity and an unblurred image") {
        requireGlContext();
        SceneBuilder builder;
        const MaterialId id = builder.addMaterial(unlitMaterial({1.0f, 1.0f, 1.0f}));
        const NodeId box = builder.addMesh(makeBox({0.3f, 0.3f, 0.3f}), id, glm::dvec3(0.0));
        const NodeId camera = addFrontCamera(builder);
        // An animation moving the box along x, 1 unit per second.
        Animation animation;
        AnimationSampler sampler;
        sampler.times = {0.0f, 10.0f};
        sampler.values = {-5, 0, 0, 5, 0, 0};
        animation.samplers.push_back(sampler);
        animation.channels.push_back({0, box, AnimationPath::Translation});
        builder.scene.animations.push_back(animation);
        Scene scene = builder.finish();
        RenderSettings settings = plainSettings(32, 32);
        settings.motionBlur.enabled = true;
        Renderer renderer;
        scene.update(4.9);
        scene.update(5.0);
        renderer.render(scene, camera, settings);
        CHECK(maxSpeedPixels(renderer.readVelocity()) > 1.0f); // moving: 0.1 units = 1.6 px
        scene.update(5.0);                                     // the same time again
        renderer.render(scene, camera, settings);
        const RgbaImageF velocity = renderer.readVelocity();
        CHECK(countNonFinite(velocity) == 0);
        CHECK(maxSpeedPixels(velocity) == 0.0f);
        CHECK(maxAbsDifference(renderer.readHdr(), renderer.readUnblurredHdr()) == 0.0f);
    }

    TEST_CASE("stability: thousands of pixels of velocity are clamped and never wrap around") {
        requireGlContext();
        // A green box near the top moves 100 units (3200 px) up in one frame; a static red strip
        // lies along the bottom edge. Taps past the top edge must read the top rows (clamp to
        // edge), never the bottom ones.
        SceneBuilder builder;
        const MaterialId green = builder.addMaterial(unlitMaterial({0.0f, 1.0f, 0.0f}));
        const MaterialId red = builder.addMaterial(unlitMaterial({1.0f, 0.0f, 0.0f}));
        const NodeId box = builder.addMesh(makeBox({0.3f, 0.3f, 0.1f}), green, glm::dvec3(0.0));
        builder.addMesh(makeBox({1.0f, 0.12f, 0.1f}), red, glm::dvec3(0.0, -0.88, 0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        setTranslation(scene, box, glm::dvec3(-0.3, 0.6 - 100.0, 0.0));
        scene.update(0.0);
        setTranslation(scene, box, glm::dvec3(-0.3, 0.12, 0.0));
        scene.update(1.0 / 30.0);
        RenderSettings settings = plainSettings(64, 64);
        settings.motionBlur.enabled = true;
        for (float maxBlur : {32.0f, 48.0f}) { // taps reach 16 / 24 px: never the strip
            settings.motionBlur.maxBlurPixels = maxBlur;
            Renderer renderer;
            renderer.render(scene, camera, settings);
            INFO("max blur " << maxBlur);
            CHECK(maxSpeedPixels(renderer.readVelocity()) > 3000.0f);
            const RgbaImageF blurred = renderer.readHdr();
            CHECK(countNonFinite(blurred) == 0);
            // The box's rows (0.3..0.9 in y: rows 3..22) keep some green and get no red.
            float redInTop = 0.0f, greenInTop = 0.0f;
            for (int y = 0; y < 30; ++y)
                for (int x = 0; x < 64; ++x) {
                    redInTop = std::max(redInTop, blurred.at(x, y)[0]);
                    greenInTop = std::max(greenInTop, blurred.at(x, y)[1]);
                }
            CHECK(redInTop == 0.0f);
            CHECK(greenInTop > 0.05f);
        }
    }

    TEST_CASE("stability: a camera cut resets history, a zoom gives the exact velocity") {
        requireGlContext();
        SceneBuilder builder;
        const MaterialId id = builder.addMaterial(unlitMaterial({1.0f, 1.0f, 1.0f}));
        builder.addMesh(makeBox({20.0f, 20.0f, 0.1f}), id, glm::dvec3(0.0, 0.0, -5.0));
        Camera lens;
        lens.yfov = 0.8;
        lens.znear = 0.1;
        lens.zfar = 100.0;
        const NodeId camera = builder.addCamera(lens, glm::dvec3(0.0), glm::dvec3(0, 0, -1));
        Scene scene = builder.finish();
        RenderSettings settings = plainSettings(32, 32);
        settings.motionBlur.enabled = true;
        Renderer renderer;

        // Zoom: yfov 0.8 -> 0.9 between frames. A point at NDC x now was at x * f_prev / f_now.
        scene.update(0.0);
        scene.cameras[0].yfov = 0.9;
        scene.update(1.0 / 30.0);
        renderer.render(scene, camera, settings);
        const RgbaImageF velocity = renderer.readVelocity();
        CHECK(countNonFinite(velocity) == 0);
        const double ratio = std::tan(0.45) / std::tan(0.4); // f_prev / f_now
        double worst = 0.0;
        for (int y = 2; y < 32; y += 5)
            for (int x = 2; x < 32; x += 5) {
                const double nx = (x + 0.5) / 16.0 - 1.0, ny = 1.0 - (y + 0.5) / 16.0;
                worst = std::max({worst, std::abs(velocity.at(x, y)[0] - (nx - nx * ratio) * 0.5),
                                  std::abs(velocity.at(x, y)[1] - (ny - ny * ratio) * 0.5)});
            }
        MESSAGE("zoom velocity: largest error " << worst << " texture units");
        CHECK(worst < 2e-3); // RG16F
        CHECK(maxSpeedPixels(velocity) > 2.0f);

        // A cut: the camera jumps and zooms back; with resetHistory nothing moves.
        scene.setMatrix(camera, glm::translate(glm::dmat4(1.0), glm::dvec3(3.0, 1.0, 0.0)));
        scene.cameras[0].yfov = 0.8;
        scene.update(2.0 / 30.0);
        renderer.render(scene, camera, settings);
        CHECK(maxSpeedPixels(renderer.readVelocity()) > 10.0f); // without the reset: a smear
        scene.setMatrix(camera, glm::translate(glm::dmat4(1.0), glm::dvec3(-3.0, 0.0, 0.0)));
        scene.cameras[0].yfov = 0.7;
        scene.resetHistory();
        scene.update(3.0 / 30.0);
        renderer.render(scene, camera, settings);
        CHECK(maxSpeedPixels(renderer.readVelocity()) == 0.0f);
        CHECK(maxAbsDifference(renderer.readHdr(), renderer.readUnblurredHdr()) == 0.0f);
    }

    TEST_CASE("stability: a node that appears has no stale previous matrix") {
        requireGlContext();
        SceneBuilder builder;
        const MaterialId id = builder.addMaterial(unlitMaterial({1.0f, 1.0f, 1.0f}));
        const NodeId mover =
            builder.addMesh(makeBox({0.2f, 0.2f, 0.1f}), id, glm::dvec3(-0.5, 0, 0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        scene.update(0.0);
        scene.update(1.0);
        // Add a box far from the origin's identity matrix, in the active scene, then move the
        // other box: the new one must not blur (previous = current), the old one must.
        Mesh mesh;
        mesh.primitives.push_back(makeBox({0.2f, 0.2f, 0.1f}));
        mesh.primitives.back().material = id;
        mesh.bounds = mesh.primitives.back().bounds;
        scene.meshes.push_back(mesh);
        Node node;
        node.mesh = MeshId{scene.meshes.size() - 1};
        node.trs.translation = glm::dvec3(0.5, 0.5, 0.0);
        const NodeId added = scene.addNode(node);
        scene.sceneRoots[scene.activeScene()].roots.push_back(added);
        REQUIRE(scene.finalize() == "");
        setTranslation(scene, mover, glm::dvec3(-0.5, -0.3, 0.0));
        scene.update(2.0);
        CHECK(scene.previousWorldMatrix(added) == scene.worldMatrix(added));
        CHECK(scene.previousWorldMatrix(mover)[3].y == 0.0); // kept its history
        RenderSettings settings = plainSettings(32, 32);
        settings.motionBlur.enabled = true;
        Renderer renderer;
        renderer.render(scene, camera, settings);
        const RgbaImageF velocity = renderer.readVelocity();
        // The added box covers x, y in [0.3, 0.7]: pixels 21..27 across, 5..11 down.
        float addedSpeed = 0.0f;
        for (int y = 6; y <= 10; ++y)
            for (int x = 22; x <= 25; ++x)
                addedSpeed =
                    std::max(addedSpeed, std::hypot(velocity.at(x, y)[0], velocity.at(x, y)[1]));
        CHECK(addedSpeed == 0.0f);
        CHECK(maxSpeedPixels(velocity) > 4.0f); // the mover moved 0.3 units = 4.8 px
    }

} // TEST_SUITE
