// Main pass against the CPU evaluation of digest eq. 2.0-2.4: one sphere, one light, a known
// material. Every sampled pixel well inside the silhouette must match within 2/255.

#include "GlTestContext.h"
#include "PhongReference.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;

enum class SpotRegion { Inside, Between, Outside };

struct PhongCase {
    const char* name;
    Light light;
    glm::dmat4 lightWorld;
    SpotFalloff falloff = SpotFalloff::Smooth;
};

struct Comparison {
    int compared = 0;
    int worst = 0;
    int regionCount[3] = {0, 0, 0}; // spot regions of the compared pixels
    double brightest = 0.0;         // largest linear channel expected (to show the test sees light)
};

Comparison renderAndCompare(const PhongCase& c) {
    requireGlContext();
    SceneBuilder builder;
    Material material = matteMaterial({0.8f, 0.5f, 0.3f});
    material.roughnessFactor = 0.5f; // shininess 7.5: a visible highlight
    material.emissiveFactor = {0.02f, 0.0f, 0.04f};
    const MaterialId materialId = builder.addMaterial(material);
    const Primitive sphere = makeSphere(1.0, 96, 48);
    const NodeId sphereNode = builder.addMesh(sphere, materialId, glm::dvec3(0.0));
    builder.addLight(c.light, c.lightWorld);
    Camera camera;
    camera.yfov = 0.8;
    camera.znear = 0.5;
    camera.zfar = 20.0;
    const glm::dvec3 eye(0.0, 0.0, 4.0);
    const NodeId cameraNode = builder.addCamera(camera, eye, glm::dvec3(0.0));
    Scene scene = builder.finish();
    scene.update(0.0);

    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.ambient = glm::vec3(0.05f);
    settings.spotFalloff = c.falloff;
    settings.shadows.enabled = false; // the sphere's own shadow is tested in ShadowGLTest
    settings.motionBlur.enabled = false;
    Renderer renderer;
    const CameraView view = CameraView::fromNode(scene, cameraNode);
    renderer.render(scene, view, settings);
    const RgbaImage8 image = renderer.readDisplay();

    const PhongMaterial phong = toPhongMaterial(material);
    const PhongLight light = toPhongLight(c.light, scene.worldMatrix(scene.lightNodes()[0]));
    const glm::dmat4 viewProjection = view.projection(1.0) * view.view();
    Comparison result;
    for (int y = 1; y < kSize; y += 3) {
        for (int x = 1; x < kSize; x += 3) {
            glm::dvec3 origin, direction;
            pixelRay(viewProjection, kSize, kSize, x, y, origin, direction);
            auto hit = intersect(sphere, scene.worldMatrix(sphereNode), origin, direction);
            // Stay off the silhouette, where a pixel centre can fall either side of an edge.
            if (!hit || glm::dot(hit->normal, -direction) < 0.3)
                continue;
            const glm::dvec3 expected = evaluatePhong(phong, {light}, glm::dvec3(settings.ambient),
                                                      hit->position, hit->normal, eye, c.falloff);
            for (int k = 0; k < 3; ++k) {
                const int difference = std::abs(int(image.at(x, y)[k]) - encodeSrgb8(expected[k]));
                result.worst = std::max(result.worst, difference);
                result.brightest = std::max(result.brightest, expected[k]);
                if (difference > 2)
                    MESSAGE("pixel " << x << "," << y << " channel " << k << ": gpu "
                                     << int(image.at(x, y)[k]) << " cpu "
                                     << encodeSrgb8(expected[k]));
            }
            if (c.light.type == LightType::Spot) {
                const double cosAngle =
                    glm::dot(glm::normalize(hit->position - glm::dvec3(light.position)),
                             light.spotDirection);
                const int region = cosAngle >= light.cosInnerCone  ? 0
                                   : cosAngle > light.cosOuterCone ? 1
                                                                   : 2;
                ++result.regionCount[region];
            }
            ++result.compared;
        }
    }
    return result;
}

Light makeLight(LightType type, float intensity) {
    Light light;
    light.type = type;
    light.intensity = intensity;
    light.color = {1.0f, 0.95f, 0.9f};
    return light;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("Phong: directional light matches digest eq. 2.0-2.4 within 2/255") {
        PhongCase c{"directional", makeLight(LightType::Directional, 2.0f),
                    aimAlong(glm::dvec3(0.0), glm::dvec3(-0.5, -0.6, -1.0))};
        const Comparison result = renderAndCompare(c);
        CHECK(result.compared > 300);
        CHECK(result.brightest > 0.3);
        CHECK(result.worst <= 2);
    }

    TEST_CASE("Phong: point light with range attenuation matches within 2/255") {
        Light light = makeLight(LightType::Point, 12.0f);
        light.range = 6.0f;
        PhongCase c{"point", light, glm::translate(glm::dmat4(1.0), glm::dvec3(1.5, 1.2, 2.0))};
        const Comparison result = renderAndCompare(c);
        CHECK(result.compared > 300);
        CHECK(result.brightest > 0.3);
        CHECK(result.worst <= 2);
    }

    TEST_CASE("Phong: spot light inside, between and outside the cones matches within 2/255") {
        Light light = makeLight(LightType::Spot, 12.0f);
        light.innerConeAngle = 0.12f;
        light.outerConeAngle = 0.3f;
        for (SpotFalloff falloff : {SpotFalloff::Smooth, SpotFalloff::Linear}) {
            CAPTURE(int(falloff));
            PhongCase c{"spot", light,
                        aimAlong(glm::dvec3(0.3, 0.2, 3.0), glm::dvec3(-0.1, -0.05, -1.0)),
                        falloff};
            const Comparison result = renderAndCompare(c);
            CHECK(result.compared > 300);
            CHECK(result.regionCount[0] > 10);
            CHECK(result.regionCount[1] > 10);
            CHECK(result.regionCount[2] > 10);
            CHECK(result.brightest > 0.3);
            CHECK(result.worst <= 2);
        }
    }

    TEST_CASE("Phong: forty lights of all three types are all summed (no fixed light cap)") {
        requireGlContext();
        SceneBuilder builder;
        Material material = matteMaterial({0.7f, 0.7f, 0.7f});
        material.roughnessFactor = 0.6f;
        const MaterialId materialId = builder.addMaterial(material);
        const Primitive sphere = makeSphere(1.0, 96, 48);
        const NodeId sphereNode = builder.addMesh(sphere, materialId, glm::dvec3(0.0));
        std::vector<Light> lights;
        for (int i = 0; i < 40; ++i) {
            Light light;
            light.type = i % 3 == 0   ? LightType::Directional
                         : i % 3 == 1 ? LightType::Point
                                      : LightType::Spot;
            light.intensity = light.type == LightType::Directional ? 0.05f : 0.4f;
            light.color = {0.5f + 0.5f * float(i % 2), 0.6f, 1.0f - 0.02f * float(i)};
            light.outerConeAngle = 0.6f;
            light.innerConeAngle = 0.3f;
            light.castsShadows = false;
            const double a = 2.0 * 3.14159265 * i / 40.0;
            const glm::dvec3 position(3.0 * std::cos(a), 1.5 * std::sin(3.0 * a),
                                      2.0 + 1.5 * std::sin(a));
            builder.addLight(light, aimAlong(position, -position));
            lights.push_back(light);
        }
        Camera camera;
        camera.yfov = 0.8;
        camera.znear = 0.5;
        camera.zfar = 20.0;
        const glm::dvec3 eye(0.0, 0.0, 4.0);
        const NodeId cameraNode = builder.addCamera(camera, eye, glm::dvec3(0.0));
        Scene scene = builder.finish();
        scene.update(0.0);

        RenderSettings settings;
        settings.width = settings.height = kSize;
        settings.ambient = glm::vec3(0.02f);
        settings.motionBlur.enabled = false;
        Renderer renderer;
        const CameraView view = CameraView::fromNode(scene, cameraNode);
        const FrameStats stats = renderer.render(scene, view, settings);
        CHECK(stats.lightCount == 40);
        const RgbaImage8 image = renderer.readDisplay();

        std::vector<PhongLight> phongLights;
        const auto lightNodes = scene.lightNodes();
        for (size_t i = 0; i < lightNodes.size(); ++i)
            phongLights.push_back(toPhongLight(lights[i], scene.worldMatrix(lightNodes[i])));
        std::vector<PhongLight> firstEight(phongLights.begin(), phongLights.begin() + 8);
        const glm::dmat4 viewProjection = view.projection(1.0) * view.view();
        int compared = 0, worst = 0, differsFromEight = 0;
        for (int y = 1; y < kSize; y += 3) {
            for (int x = 1; x < kSize; x += 3) {
                glm::dvec3 origin, direction;
                pixelRay(viewProjection, kSize, kSize, x, y, origin, direction);
                auto hit = intersect(sphere, scene.worldMatrix(sphereNode), origin, direction);
                if (!hit || glm::dot(hit->normal, -direction) < 0.3)
                    continue;
                const glm::dvec3 expected = evaluatePhong(
                    toPhongMaterial(material), phongLights, glm::dvec3(settings.ambient),
                    hit->position, hit->normal, eye, SpotFalloff::Smooth);
                const glm::dvec3 partial = evaluatePhong(
                    toPhongMaterial(material), firstEight, glm::dvec3(settings.ambient),
                    hit->position, hit->normal, eye, SpotFalloff::Smooth);
                for (int k = 0; k < 3; ++k) {
                    worst = std::max(worst,
                                     std::abs(int(image.at(x, y)[k]) - encodeSrgb8(expected[k])));
                    differsFromEight +=
                        std::abs(encodeSrgb8(partial[k]) - encodeSrgb8(expected[k])) > 10;
                }
                ++compared;
            }
        }
        CHECK(compared > 300);
        CHECK(differsFromEight > 100); // the later lights matter: a cap at 8 would be caught
        CHECK(worst <= 2);
    }

} // TEST_SUITE
