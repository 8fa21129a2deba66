// Cascaded shadow maps (ShadowSettings::cascades) against the Embree hard-shadow reference on a
// long ground seen from a low camera, with casters near and far: the cascades must cut the
// misclassified pixels of one map, shadow every cascade's depth range correctly, and change
// nothing for a frame without a directional light.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "render/core/ShadowCascades.h"
#include "render/reference/ErrorMetrics.h"
#include "render/reference/ShadowReference.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;
constexpr double kCameraHeight = 3.0;
constexpr double kFar = 150.0; // the camera's zfar, nearer than the scene's far side

struct Pole {
    glm::dvec3 centre;
    glm::dvec3 half;
};

// Poles along the view, each wider and taller with distance so its shadow covers pixels.
std::vector<Pole> poles() {
    std::vector<Pole> result;
    for (double d : {3.0, 4.5, 6.0, 8.0, 12.0, 15.0, 18.0, 26.0, 32.0, 40.0, 60.0, 80.0, 110.0}) {
        const double width = 0.05 + 0.015 * d, height = 1.5 + 0.04 * d;
        for (double side : {-1.0, 1.0})
            result.push_back({glm::dvec3(side * (0.8 + 0.12 * d), height, -d),
                              glm::dvec3(width, height, width)});
    }
    return result;
}

struct CascadeScene {
    Scene scene;
    NodeId camera;
};

// A 240 m ground, the poles, a low sun shining towards the camera and to the side.
CascadeScene makeCascadeScene(bool directional) {
    SceneBuilder builder;
    const MaterialId grey = builder.addMaterial(matteMaterial(glm::vec3(0.8f)));
    builder.addMesh(makePlane(120.0f), grey, glm::dvec3(0.0, 0.0, -100.0));
    const Primitive box = makeBox(glm::vec3(1.0f));
    for (const Pole& pole : poles())
        builder.addMesh(box, grey, pole.centre, pole.half);
    Light light;
    if (directional) {
        light.type = LightType::Directional;
        light.intensity = 2.0f;
        builder.addLight(light, aimAlong(glm::dvec3(0.0), glm::dvec3(0.45, -0.55, 0.7)));
    } else {
        light.type = LightType::Spot;
        light.intensity = 400.0f;
        light.outerConeAngle = 0.7f;
        light.innerConeAngle = 0.4f;
        const glm::dvec3 position(-4.0, 12.0, -6.0);
        builder.addLight(light, aimAlong(position, glm::dvec3(0.0, 0.0, -14.0) - position));
    }
    Camera camera;
    camera.yfov = 0.8;
    camera.znear = 0.1;
    camera.zfar = kFar;
    const NodeId cameraNode =
        builder.addCamera(camera, {0.0, kCameraHeight, 0.0}, {0.0, 1.2, -20.0});
    CascadeScene s{builder.finish(), cameraNode};
    s.scene.update(0.0);
    return s;
}

RenderSettings cascadeSettings(int cascades) {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.motionBlur.enabled = false;
    settings.shadowFactorOutput = true;
    settings.shadows.mapSize = 512;
    settings.shadows.cascades = cascades;
    return settings;
}

// Distance along a ray to an axis-aligned box (slabs), infinity when it misses.
double rayBox(const glm::dvec3& origin, const glm::dvec3& direction, const glm::dvec3& lo,
              const glm::dvec3& hi) {
    double enter = 0.0, leave = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        const double t0 = (lo[a] - origin[a]) / direction[a];
        const double t1 = (hi[a] - origin[a]) / direction[a];
        enter = std::max(enter, std::min(t0, t1));
        leave = std::min(leave, std::max(t0, t1));
    }
    return enter <= leave ? enter : std::numeric_limits<double>::infinity();
}

// Per pixel (rows top to bottom) the view depth of what it shows, traced here against the
// scene's own shapes; infinity for the sky.
std::vector<double> viewDepths(const CameraView& view) {
    const glm::dmat4 inverse = glm::inverse(view.projection(1.0) * view.view());
    const glm::dvec3 eye = view.position();
    const glm::dvec3 forward = -glm::dvec3(view.world[2]);
    std::vector<double> depths(size_t(kSize) * kSize, std::numeric_limits<double>::infinity());
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::dvec2 ndc((x + 0.5) / kSize * 2.0 - 1.0, 1.0 - (y + 0.5) / kSize * 2.0);
            glm::dvec4 far = inverse * glm::dvec4(ndc, 1.0, 1.0);
            const glm::dvec3 direction = glm::normalize(glm::dvec3(far) / far.w - eye);
            double t = std::numeric_limits<double>::infinity();
            if (direction.y < 0.0) {
                const glm::dvec3 hit = eye + direction * (-eye.y / direction.y);
                if (std::abs(hit.x) <= 120.0 && hit.z >= -220.0 && hit.z <= 20.0)
                    t = -eye.y / direction.y;
            }
            for (const Pole& pole : poles())
                t = std::min(
                    t, rayBox(eye, direction, pole.centre - pole.half, pole.centre + pole.half));
            depths[size_t(y) * kSize + size_t(x)] = t * glm::dot(direction, forward);
        }
    return depths;
}

struct RangeAgreement {
    int shadowed = 0, shadowedAgree = 0; // reference shadowed pixels, and those the map shadows
    int lit = 0, litAgree = 0;
};

// Agreement per view-depth range [splits[c], splits[c + 1]) over the pixels the reference
// compares (geometry, N.L > 0).
std::array<RangeAgreement, kMaxShadowCascades>
agreementByRange(const RgbaImageF& factors, const ShadowReference& reference,
                 const std::vector<double>& depths, const std::array<double, 5>& splits) {
    std::array<RangeAgreement, kMaxShadowCascades> result{};
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const float visibility = reference.visibilityAt(0, x, y);
            const float factor = factors.at(x, y)[0];
            if (visibility < 0.0f || reference.nDotLAt(0, x, y) <= 0.0f || factor < 0.0f)
                continue;
            const double depth = depths[size_t(y) * kSize + size_t(x)];
            for (int c = 0; c < kMaxShadowCascades; ++c) {
                if (depth < splits[size_t(c)] || depth >= splits[size_t(c) + 1])
                    continue;
                RangeAgreement& r = result[size_t(c)];
                if (visibility < 0.5f) {
                    ++r.shadowed;
                    r.shadowedAgree += factor < 0.5f;
                } else {
                    ++r.lit;
                    r.litAgree += factor >= 0.5f;
                }
            }
        }
    return result;
}

} // namespace

TEST_CASE("four shadow cascades cut the misclassified pixels of one map at a low camera") {
    requireGlContext();
    CascadeScene s = makeCascadeScene(true);
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    Renderer renderer;
    double percent[5] = {};
    ShadowReference reference;
    for (int cascades : {1, 2, 4}) {
        const FrameStats stats = renderer.render(s.scene, view, cascadeSettings(cascades));
        if (cascades == 1)
            reference = traceShadowReference(s.scene, view, kSize, kSize, renderer.frameLights());
        const ShadowAgreement a = compareShadows(renderer.readShadowFactors(), reference, 0);
        MESSAGE(cascades, " cascade(s): ", a.comparedPixels, " px compared, ",
                a.misclassifiedPercent, " % misclassified, RMSE ", a.rmse);
        CHECK(a.comparedPixels > 4000);
        CHECK(stats.passes.shadow == size_t(cascades)); // one depth render per cascade
        percent[cascades] = a.misclassifiedPercent;
    }
    // Measured on llvmpipe: see the figures in docs/rendering.md ("Cascades").
    CHECK(percent[1] > 1.0);
    CHECK(percent[4] * 4.0 < percent[1]);
    CHECK(percent[2] < percent[1]);
}

TEST_CASE("every cascade's depth range is shadowed where the reference is") {
    requireGlContext();
    CascadeScene s = makeCascadeScene(true);
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    Renderer renderer;
    const RenderSettings settings = cascadeSettings(4);
    renderer.render(s.scene, view, cascadeSettings(1));
    const ShadowReference reference =
        traceShadowReference(s.scene, view, kSize, kSize, renderer.frameLights());
    const auto splits = cascadeSplits(0.1, kFar, 4, double(settings.shadows.cascadeSplitLambda));
    const std::vector<double> depths = viewDepths(view);
    const auto single = agreementByRange(renderer.readShadowFactors(), reference, depths, splits);
    renderer.render(s.scene, view, settings);
    const auto ranges = agreementByRange(renderer.readShadowFactors(), reference, depths, splits);
    // Measured on llvmpipe (512 texels, grid16): 89, 89, 88 and 65 % of the shadowed pixels
    // agree per range with four cascades (the rest are penumbra pixels at the edges of shadows
    // a few pixels wide), 100 % of the lit ones; one map agrees on far fewer shadowed pixels.
    const double minShadowed[4] = {0.85, 0.85, 0.8, 0.5};
    for (int c = 0; c < 4; ++c) {
        const RangeAgreement& r = ranges[size_t(c)];
        const RangeAgreement& one = single[size_t(c)];
        MESSAGE("cascade ", c, " (", splits[size_t(c)], "..", splits[size_t(c) + 1],
                " m): ", r.shadowedAgree, "/", r.shadowed, " shadowed and ", r.litAgree, "/", r.lit,
                " lit pixels agree; one map: ", one.shadowedAgree, "/", one.shadowed, " and ",
                one.litAgree, "/", one.lit);
        REQUIRE(r.shadowed == one.shadowed); // the same reference pixels
        CHECK(r.shadowed >= 20);
        CHECK(r.lit >= 200);
        CHECK(double(r.shadowedAgree) >= minShadowed[c] * r.shadowed);
        CHECK(double(r.litAgree) >= 0.98 * r.lit);
        CHECK(r.shadowedAgree + r.litAgree >= one.shadowedAgree + one.litAgree);
    }
}

TEST_CASE("cascades change nothing in a frame without a directional light") {
    requireGlContext();
    CascadeScene s = makeCascadeScene(false);
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    Renderer renderer;
    RenderSettings one = cascadeSettings(1);
    one.shadowFactorOutput = false;
    RenderSettings four = one;
    four.shadows.cascades = 4;
    renderer.render(s.scene, view, one);
    const RgbaImage8 single = renderer.readDisplay();
    const FrameStats stats = renderer.render(s.scene, view, four);
    CHECK(stats.shadowMaps == 1); // the spot's map, no atlas
    CHECK(renderer.readDisplay().pixels == single.pixels);
    // And with the sun they do change the image (the comparison above can fail).
    CascadeScene sunny = makeCascadeScene(true);
    const CameraView sunView = CameraView::fromNode(sunny.scene, sunny.camera);
    renderer.render(sunny.scene, sunView, one);
    const RgbaImage8 sunSingle = renderer.readDisplay();
    renderer.render(sunny.scene, sunView, four);
    CHECK(renderer.readDisplay().pixels != sunSingle.pixels);
}

TEST_CASE("a still frame reuses the cascade atlas, a moved camera renders it again") {
    requireGlContext();
    CascadeScene s = makeCascadeScene(true);
    CameraView view = CameraView::fromNode(s.scene, s.camera);
    Renderer renderer;
    RenderSettings settings = cascadeSettings(3);
    settings.shadowFactorOutput = false;
    const FrameStats first = renderer.render(s.scene, view, settings);
    CHECK(first.shadowMapsRendered == 1); // the atlas counts as one map
    CHECK(first.passes.shadow == 3);
    CHECK(first.shadowMapBytes == size_t(2 * 512) * size_t(2 * 512) * 4); // 2x2 tiles
    const RgbaImage8 image = renderer.readDisplay();
    const FrameStats still = renderer.render(s.scene, view, settings);
    CHECK(still.shadowMapsReused == 1);
    CHECK(still.passes.shadow == 0);
    CHECK(renderer.readDisplay().pixels == image.pixels);
    view.world = glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.0, -0.5)) * view.world;
    view.clearHistory();
    const FrameStats moved = renderer.render(s.scene, view, settings);
    CHECK(moved.shadowMapsRendered == 1);
    CHECK(moved.passes.shadow == 3);
    // Back to one map: the atlas is freed.
    settings.shadows.cascades = 1;
    const FrameStats single = renderer.render(s.scene, view, settings);
    CHECK(single.shadowMapBytes == size_t(512) * 512 * 4);
}
