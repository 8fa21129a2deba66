// More point shadows than texture units allow (the cube-map array) and the maxPointShadows budget:
// eight ranged point lights over a ground plane, each with a small plate beside it in its own
// direction, seen from above. Each light's shadow is measured against that light's own
// contribution, rendered with the light alone.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "render/Renderer.h"
#include "render/core/CameraView.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 192;
constexpr int kLights = 8;
constexpr double kLightHeight = 2.0;
constexpr double kPlateHeight = 1.0;
constexpr double kPlateDistance = 0.7; // horizontally from its light
constexpr float kRange = 3.5f;         // lights the ground up to 2.87 from below the light
// The camera is off the grid's centre so that no two lights are equally far from it.
const glm::dvec3 kEye(1.0, 20.0, 0.5);

// A 4 x 2 grid 6 apart: the lit discs on the ground (radius 2.87) do not touch.
glm::dvec3 lightPosition(int k) {
    return {-9.0 + 6.0 * (k % 4), kLightHeight, k < 4 ? -3.0 : 3.0};
}

// Light k's plate lies towards k * 45 degrees: every light's cube holds its occluder somewhere
// else, so a light reading another light's cube finds no occluder where its own shadow falls.
glm::dvec3 plateDirection(int k) {
    const double angle = k * std::numbers::pi / 4.0;
    return {std::cos(angle), 0.0, std::sin(angle)};
}

// The ground point that the plate's centre shadows (the ray from the light through it), and its
// mirror image across the light, which light k lights just as much and nothing shadows.
glm::dvec3 shadowPoint(int k, double side = 1.0) {
    const double reach = kPlateDistance * kLightHeight / (kLightHeight - kPlateHeight);
    glm::dvec3 p = lightPosition(k) + side * reach * plateDirection(k);
    p.y = 0.0;
    return p;
}

// `onlyLight`: just that light (none: all eight; -1: no light at all). `hiddenLight`: a ninth
// point light 2 above the camera, nearer it than any other, whose range (1) reaches nothing in
// view.
Scene makeScene(std::optional<int> onlyLight = std::nullopt, bool hiddenLight = false) {
    SceneBuilder builder;
    const MaterialId material = builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f}));
    builder.addMesh(makePlane(14.0f), material, glm::dvec3(0.0));
    for (int k = 0; k < kLights; ++k) {
        // The plate (0.5 across) shadows a square 1.0 across around shadowPoint(k).
        builder.addMesh(makeBox({0.25f, 0.02f, 0.25f}), material,
                        lightPosition(k) + kPlateDistance * plateDirection(k) +
                            glm::dvec3(0.0, kPlateHeight - kLightHeight, 0.0));
        if (onlyLight && *onlyLight != k)
            continue;
        Light light;
        light.type = LightType::Point;
        light.intensity = 10.0f + 3.0f * float(k); // each light its own contribution
        light.range = kRange;
        builder.addLight(light, glm::translate(glm::dmat4(1.0), lightPosition(k)));
    }
    if (hiddenLight) {
        Light light;
        light.type = LightType::Point;
        light.intensity = 10.0f;
        light.range = 1.0f;
        builder.addLight(light, glm::translate(glm::dmat4(1.0), kEye + glm::dvec3(0.0, 2.0, 0.0)));
    }
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 13.0;
    camera.znear = 0.1;
    camera.zfar = 40.0;
    builder.addCamera(camera, kEye, glm::dvec3(kEye.x, 0.0, kEye.z), glm::dvec3(0.0, 0.0, -1.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    return scene;
}

RenderSettings pointShadowSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.ambient = glm::vec3(0.1f);
    settings.motionBlur.enabled = false;
    settings.keepHdr = true; // linear values: contributions add
    settings.defaultLight = false;
    settings.shadows.mapSize = 256;
    return settings;
}

struct Frame {
    RgbaImageF image;
    FrameStats stats;
    CameraView view;
};

Frame renderScene(const Scene& scene, const RenderSettings& settings) {
    Renderer renderer;
    Frame frame{{}, {}, CameraView::fromNode(scene, scene.cameraNodes().front())};
    frame.stats = renderer.render(scene, frame.view, settings);
    frame.image = renderer.readHdr();
    return frame;
}

// Linear red at the pixel that sees ground point `p`.
float redAt(const Frame& frame, const glm::dvec3& p) {
    const glm::dvec4 clip = frame.view.projection(1.0) * frame.view.view() * glm::dvec4(p, 1.0);
    const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    const int x = int((ndc.x * 0.5 + 0.5) * kSize), y = int((0.5 - ndc.y * 0.5) * kSize);
    REQUIRE((x >= 0 && x < kSize && y >= 0 && y < kSize));
    return frame.image.at(x, y)[0];
}

// What light k alone gives at its shadow point and at the mirror point (unshadowed), and the
// ambient-only value at the shadow point (no light at all).
struct Alone {
    float shadowPoint = 0.0f, mirrorPoint = 0.0f, ambient = 0.0f;
    float contribution() const { return shadowPoint - ambient; } // light k's share there
};

std::array<Alone, kLights> aloneValues() {
    RenderSettings unshadowed = pointShadowSettings();
    unshadowed.shadows.enabled = false;
    const Frame ambient = renderScene(makeScene(-1), unshadowed);
    std::array<Alone, kLights> result{};
    for (int k = 0; k < kLights; ++k) {
        const Frame alone = renderScene(makeScene(k), unshadowed);
        result[k] = {redAt(alone, shadowPoint(k)), redAt(alone, shadowPoint(k, -1.0)),
                     redAt(ambient, shadowPoint(k))};
    }
    return result;
}

// The lights maxPointShadows = `budget` must pick (ShadowPass.h): all eight light something
// visible, so the nearest the camera.
std::vector<int> nearestLights(int budget) {
    std::vector<int> order(kLights);
    for (int k = 0; k < kLights; ++k)
        order[k] = k;
    std::sort(order.begin(), order.end(), [](int a, int b) {
        return glm::length(lightPosition(a) - kEye) < glm::length(lightPosition(b) - kEye);
    });
    order.resize(size_t(budget));
    return order;
}

// Checks every light's shadow with all eight lit (the other lights' ranges do not reach light k's
// points): a light in `casting` takes its whole contribution off its shadow point, which keeps
// only the ambient, while the mirror point keeps what light k alone gives it; any other light
// leaves both points as light k alone lights them.
void checkShadows(const Frame& full, const std::vector<int>& casting,
                  const std::array<Alone, kLights>& alone) {
    for (int k = 0; k < kLights; ++k) {
        CAPTURE(k);
        const bool casts = std::find(casting.begin(), casting.end(), k) != casting.end();
        CAPTURE(casts);
        const float contribution = alone[k].contribution();
        REQUIRE(contribution > 0.05f); // the measurement can fail
        const float tolerance = 0.005f * contribution + 2e-3f;
        const float shadowed = redAt(full, shadowPoint(k));
        const float lit = redAt(full, shadowPoint(k, -1.0));
        CAPTURE(contribution);
        CAPTURE(alone[k].shadowPoint);
        CAPTURE(alone[k].mirrorPoint);
        CHECK(std::abs(lit - alone[k].mirrorPoint) <= tolerance);
        CHECK(std::abs(shadowed - (alone[k].shadowPoint - (casts ? contribution : 0.0f))) <=
              tolerance);
    }
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("point shadows: eight lights share the cube array, each reads its own cube") {
        requireGlContext();
        const std::array<Alone, kLights> alone = aloneValues();
        const Frame full = renderScene(makeScene(), pointShadowSettings());
        CHECK(full.stats.shadowMaps == 8); // past the four cube units: the array
        CHECK(full.stats.droppedShadowLights == 0);
        CHECK(full.stats.passes.shadow == 8 * 6);
        // Eight 256 x 256 cubes of 24-bit depth (4 bytes a texel).
        CHECK(full.stats.shadowMapBytes == size_t(8) * 6 * 256 * 256 * 4);
        checkShadows(full, nearestLights(8), alone);
    }

    TEST_CASE("point shadows: past maxPointShadows the farthest lights cast none") {
        requireGlContext();
        const std::array<Alone, kLights> alone = aloneValues();
        for (int budget : {6, 3}) { // the array, then single cubes
            CAPTURE(budget);
            RenderSettings settings = pointShadowSettings();
            settings.shadows.maxPointShadows = budget;
            const Frame full = renderScene(makeScene(), settings);
            CHECK(full.stats.shadowMaps == size_t(budget));
            CHECK(full.stats.droppedShadowLights == size_t(kLights - budget));
            checkShadows(full, nearestLights(budget), alone);
        }
    }

    TEST_CASE("point shadows: a light out of view takes no slot of the budget, skipping or not") {
        requireGlContext();
        const std::array<Alone, kLights> alone = aloneValues();
        for (bool skip : {true, false}) {
            CAPTURE(skip);
            RenderSettings settings = pointShadowSettings();
            settings.skipUnneededWork = skip;
            settings.shadows.maxPointShadows = 3;
            const Frame full = renderScene(makeScene(std::nullopt, true), settings);
            CHECK(full.stats.shadowMaps == 3);
            // Skipping culls the hidden light; without, it is ranked after every visible one.
            CHECK(full.stats.culledShadowLights == (skip ? 1u : 0u));
            CHECK(full.stats.droppedShadowLights == (skip ? 5u : 6u));
            checkShadows(full, nearestLights(3), alone);
        }
    }

    TEST_CASE("point shadows: the array's cubes all take the largest per-light size") {
        requireGlContext();
        RenderSettings settings = pointShadowSettings();
        settings.shadows.mapSize = 64;
        settings.shadows.mapSizePerLight = {0, 0, 128}; // light 2 asks for more
        const Frame full = renderScene(makeScene(), settings);
        CHECK(full.stats.shadowMaps == 8);
        CHECK(full.stats.shadowMapBytes == size_t(8) * 6 * 128 * 128 * 4);
    }
}
