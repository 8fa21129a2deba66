// Shadow mapping: footprints, acne, PCF penumbra width and cube maps, each measured in the
// rendered image against positions computed on the CPU.

#include "GlTestContext.h"
#include "PhongReference.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;
constexpr float kPlaneHalf = 3.0f;

// A plane at y = 0 seen straight down by an orthographic camera (one pixel = 6/128 units),
// optionally with a box floating over it, lit by one directional light.
struct TopDownScene {
    Scene scene;
    NodeId camera;
    Material material = matteMaterial({0.7f, 0.7f, 0.7f});
    glm::dvec3 lightDirection;
};

TopDownScene makeTopDown(const glm::dvec3& lightDirection, bool withBox) {
    TopDownScene s;
    s.lightDirection = glm::normalize(lightDirection);
    SceneBuilder builder;
    const MaterialId material = builder.addMaterial(s.material);
    builder.addMesh(makePlane(kPlaneHalf), material, glm::dvec3(0.0));
    if (withBox) // x, z in [-0.5, 0.5], y in [1, 1.5]
        builder.addMesh(makeBox({0.5f, 0.25f, 0.5f}), material, glm::dvec3(0.0, 1.25, 0.0));
    Light light;
    light.type = LightType::Directional;
    light.intensity = 2.5f;
    builder.addLight(light, aimAlong(glm::dvec3(0.0), s.lightDirection));
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = kPlaneHalf;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    s.camera = builder.addCamera(camera, glm::dvec3(0.0, 10.0, 0.0), glm::dvec3(0.0),
                                 glm::dvec3(0.0, 0.0, -1.0));
    s.scene = builder.finish();
    s.scene.update(0.0);
    return s;
}

RenderSettings shadowSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.ambient = glm::vec3(0.1f);
    settings.motionBlur.enabled = false;
    return settings;
}

// Where pixel (x, y)'s ray meets the plane y = 0.
glm::dvec3 groundPoint(const CameraView& view, int x, int y) {
    glm::dvec3 origin, direction;
    pixelRay(view.projection(1.0) * view.view(), kSize, kSize, x, y, origin, direction);
    return origin + direction * (-origin.y / direction.y);
}

struct Levels {
    int lit;    // expected 8-bit red of a lit ground pixel
    int shadow; // expected 8-bit red of a shadowed ground pixel (ambient only)
};

Levels expectedLevels(const TopDownScene& s, const RenderSettings& settings) {
    const PhongMaterial material = toPhongMaterial(s.material);
    const PhongLight light =
        toPhongLight(s.scene.lights[0], s.scene.worldMatrix(s.scene.lightNodes()[0]));
    const glm::dvec3 eye(0.0, 10.0, 0.0);
    // The specular term depends on the position; take the plane's centre for the lit level and
    // allow its small spread below.
    const glm::dvec3 lit =
        evaluatePhong(material, {light}, glm::dvec3(settings.ambient), glm::dvec3(0.0),
                      glm::dvec3(0, 1, 0), eye, SpotFalloff::Smooth);
    const glm::dvec3 dark =
        evaluatePhong(material, {}, glm::dvec3(settings.ambient), glm::dvec3(0.0),
                      glm::dvec3(0, 1, 0), eye, SpotFalloff::Smooth);
    return {encodeSrgb8(lit.r), encodeSrgb8(dark.r)};
}

// Fraction of ground pixels darker than the lit level by more than 3/255.
double acneFraction(const glm::dvec3& lightDirection, const RenderSettings& settings) {
    TopDownScene s = makeTopDown(lightDirection, false);
    Renderer renderer;
    const CameraView view = CameraView::fromNode(s.scene, s.camera);
    renderer.render(s.scene, view, settings);
    const RgbaImage8 image = renderer.readDisplay();
    RenderSettings unshadowed = settings;
    unshadowed.shadows.enabled = false;
    renderer.render(s.scene, view, unshadowed);
    const RgbaImage8 reference = renderer.readDisplay();
    int dark = 0, total = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            ++total;
            if (int(image.at(x, y)[0]) < int(reference.at(x, y)[0]) - 3)
                ++dark;
        }
    }
    return double(dark) / total;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("shadow: box over a plane shadows exactly its projected footprint") {
        requireGlContext();
        // Light travels +x and down: a point at height h lands 1.5 h further along x, so the box
        // (x in [-0.5, 0.5], y in [1, 1.5]) shadows x in [1.0, 2.75], z in [-0.5, 0.5].
        TopDownScene s = makeTopDown(glm::dvec3(1.5, -1.0, 0.0), true);
        for (PcfMode pcf :
             {PcfMode::Hardware2x2, PcfMode::Grid16, PcfMode::Grid64, PcfMode::Poisson}) {
            CAPTURE(std::string(toString(pcf)));
            RenderSettings settings = shadowSettings();
            settings.shadows.pcf = pcf;
            Renderer renderer;
            const CameraView view = CameraView::fromNode(s.scene, s.camera);
            renderer.render(s.scene, view, settings);
            const RgbaImage8 image = renderer.readDisplay();
            dumpImage(std::string("footprint-") + toString(pcf), image);
            const Levels levels = expectedLevels(s, settings);
            REQUIRE(levels.lit - levels.shadow > 60);

            const double margin = 0.25; // PCF and bias blur the edge by less than this (5 pixels)
            int inside = 0, insideDark = 0, outside = 0, outsideLit = 0;
            for (int y = 0; y < kSize; ++y) {
                for (int x = 0; x < kSize; ++x) {
                    const glm::dvec3 p = groundPoint(view, x, y);
                    const int red = image.at(x, y)[0];
                    const bool inFootprint =
                        p.x > 1.0 + margin && p.x < 2.75 - margin && std::abs(p.z) < 0.5 - margin;
                    const bool clear =
                        (p.x < 1.0 - margin || p.x > 2.75 + margin ||
                         std::abs(p.z) > 0.5 + margin) &&
                        // not under the box itself (the camera sees its top there)
                        (std::abs(p.x) > 0.5 + margin || std::abs(p.z) > 0.5 + margin) &&
                        std::abs(p.x) < kPlaneHalf - 0.1 && std::abs(p.z) < kPlaneHalf - 0.1;
                    if (inFootprint) {
                        ++inside;
                        insideDark += std::abs(red - levels.shadow) <= 2;
                    } else if (clear) {
                        ++outside;
                        outsideLit += std::abs(red - levels.lit) <= 3;
                    }
                }
            }
            CHECK(inside > 200);
            CHECK(insideDark == inside);
            CHECK(outside > 8000);
            CHECK(outsideLit == outside);
        }
    }

    TEST_CASE("shadow: a plane facing the light has no acne with the default bias") {
        requireGlContext();
        RenderSettings settings = shadowSettings();
        // Straight on, 45 degrees and 70 degrees from the normal (grazing light is the hard case).
        for (double angle : {0.0, 45.0, 70.0}) {
            CAPTURE(angle);
            const double a = angle * std::numbers::pi / 180.0;
            const glm::dvec3 direction(std::sin(a), -std::cos(a), 0.3 * std::sin(a));
            for (PcfMode pcf : {PcfMode::Hardware2x2, PcfMode::Grid64, PcfMode::Poisson}) {
                CAPTURE(std::string(toString(pcf)));
                settings.shadows.pcf = pcf;
                CHECK(acneFraction(direction, settings) < 0.001);
            }
        }
    }

    TEST_CASE("shadow: without any bias the same plane shows acne (the measurement can fail)") {
        requireGlContext();
        RenderSettings settings = shadowSettings();
        settings.shadows.pcf = PcfMode::Grid4;
        settings.shadows.constantBias = 0.0f;
        settings.shadows.slopeBias = 0.0f;
        settings.shadows.slopeBiasUnits = 0.0f;
        settings.shadows.normalOffset = 0.0f;
        const double acne = acneFraction(glm::dvec3(0.8, -0.5, 0.2), settings);
        MESSAGE("acne without bias: " << acne * 100.0 << "% of pixels");
        CHECK(acne > 0.01);
    }

    TEST_CASE("shadow: PCF widens the penumbra monotonically with the tap count") {
        requireGlContext();
        TopDownScene s = makeTopDown(glm::dvec3(1.5, -1.0, 0.0), true);
        const CameraView view = CameraView::fromNode(s.scene, s.camera);
        std::vector<double> widths;
        for (PcfMode pcf :
             {PcfMode::Hardware2x2, PcfMode::Grid4, PcfMode::Grid16, PcfMode::Grid64}) {
            RenderSettings settings = shadowSettings();
            settings.shadows.pcf = pcf;
            settings.shadows.mapSize = 128; // coarse texels: a penumbra several pixels wide
            Renderer renderer;
            renderer.render(s.scene, view, settings);
            const RgbaImage8 image = renderer.readDisplay();
            const Levels levels = expectedLevels(s, settings);
            // Count partly shadowed pixels along the footprint's long edges and its near edge.
            int partial = 0, rows = 0;
            for (int y = 0; y < kSize; ++y) {
                const glm::dvec3 row = groundPoint(view, kSize / 2, y);
                if (std::abs(row.z) > 0.3)
                    continue;
                ++rows;
                for (int x = 0; x < kSize; ++x) {
                    const glm::dvec3 p = groundPoint(view, x, y);
                    if (p.x < 0.6 || p.x > 1.6)
                        continue; // the edge at x = 1.0
                    const int red = image.at(x, y)[0];
                    partial += red > levels.shadow + 3 && red < levels.lit - 3;
                }
            }
            widths.push_back(double(partial) / rows);
            MESSAGE(std::string(toString(pcf)) << ": penumbra " << widths.back() << " pixels");
        }
        CHECK(widths[0] <= widths[1]);
        CHECK(widths[1] < widths[2]);
        CHECK(widths[2] < widths[3]);
        CHECK(widths[3] > 4.0); // 8 texels of 8/128 world units at 128/6 pixels per unit: ~10
    }

    TEST_CASE("shadow: a point light's cube map shadows on all six faces") {
        requireGlContext();
        SceneBuilder builder;
        const MaterialId material = builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f}));
        builder.addMesh(makeRoom(3.0f), material, glm::dvec3(0.0));
        const glm::dvec3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        for (const auto& axis : axes) // a small occluder one unit from the light on every axis
            builder.addMesh(makeBox(glm::vec3(0.2f)), material, axis);
        Light light;
        light.type = LightType::Point;
        light.intensity = 25.0f;
        builder.addLight(light, glm::dmat4(1.0));
        Camera camera;
        camera.yfov = 1.2;
        camera.znear = 0.05;
        camera.zfar = 20.0;
        std::vector<NodeId> cameras;
        for (const auto& a : axes) {
            // Look at the wall along `a` from 1.5 units to the side, so the occluder (seen at 56
            // degrees) and its shadow (27 degrees) are apart in the image.
            const glm::dvec3 side = std::abs(a.y) > 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
            const glm::dvec3 up = glm::cross(a, side);
            cameras.push_back(builder.addCamera(camera, side * 1.5, a * 3.0 + side * 1.5, up));
        }
        Scene scene = builder.finish();
        scene.update(0.0);

        RenderSettings settings = shadowSettings();
        settings.shadows.mapSize = 256;
        Renderer renderer;
        for (size_t face = 0; face < 6; ++face) {
            CAPTURE(face);
            const CameraView view = CameraView::fromNode(scene, cameras[face]);
            renderer.render(scene, view, settings);
            const RgbaImage8 image = renderer.readDisplay();
            const glm::dmat4 viewProjection = view.projection(1.0) * view.view();
            auto pixelOf = [&](const glm::dvec3& world) {
                glm::dvec4 clip = viewProjection * glm::dvec4(world, 1.0);
                const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
                return glm::ivec2(int((ndc.x * 0.5 + 0.5) * kSize),
                                  int((0.5 - ndc.y * 0.5) * kSize));
            };
            const glm::dvec3 a = axes[face];
            const glm::dvec3 side = std::abs(a.y) > 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
            const glm::dvec3 third = glm::cross(a, side);
            // The occluder's shadow covers +-0.6 around the wall's centre; 1.4 away is lit.
            const glm::ivec2 shadowed = pixelOf(a * 3.0);
            const glm::ivec2 lit1 = pixelOf(a * 3.0 + third * 1.4);
            const glm::ivec2 lit2 = pixelOf(a * 3.0 - third * 1.4);
            for (const auto& p : {shadowed, lit1, lit2})
                REQUIRE((p.x >= 0 && p.x < kSize && p.y >= 0 && p.y < kSize));
            const int dark = image.at(shadowed.x, shadowed.y)[0];
            const int bright = std::min(image.at(lit1.x, lit1.y)[0], image.at(lit2.x, lit2.y)[0]);
            // Ambient only (0.1 * 0.7 linear = 74/255 in sRGB) inside, far brighter outside.
            CHECK(std::abs(dark - encodeSrgb8(0.07)) <= 2);
            CHECK(bright > dark + 60);
        }
    }

    TEST_CASE("shadow: the default bias keeps the shadow attached to a box resting on the plane") {
        requireGlContext();
        SceneBuilder builder;
        Material matte = matteMaterial({0.7f, 0.7f, 0.7f});
        const MaterialId material = builder.addMaterial(matte);
        builder.addMesh(makePlane(kPlaneHalf), material, glm::dvec3(0.0));
        // x, z in [-0.5, 0.5], y in [0, 0.5]; light travels +x and down at 45 degrees, so the
        // shadow covers x in [0.5, 1.0] right next to the box's side.
        builder.addMesh(makeBox({0.5f, 0.25f, 0.5f}), material, glm::dvec3(0.0, 0.25, 0.0));
        Light light;
        light.type = LightType::Directional;
        light.intensity = 2.5f;
        builder.addLight(light, aimAlong(glm::dvec3(0.0), glm::dvec3(1.0, -1.0, 0.0)));
        Camera camera;
        camera.type = Camera::Type::Orthographic;
        camera.xmag = camera.ymag = kPlaneHalf;
        camera.znear = 0.1;
        camera.zfar = 20.0;
        const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.0, 10.0, 0.0),
                                                    glm::dvec3(0.0), glm::dvec3(0.0, 0.0, -1.0));
        Scene scene = builder.finish();
        scene.update(0.0);
        const CameraView view = CameraView::fromNode(scene, cameraNode);
        const int shadowLevel = encodeSrgb8(0.1 * 0.7);
        for (PcfMode pcf :
             {PcfMode::Hardware2x2, PcfMode::Grid16, PcfMode::Grid64, PcfMode::Poisson}) {
            CAPTURE(std::string(toString(pcf)));
            RenderSettings settings = shadowSettings();
            settings.shadows.pcf = pcf;
            Renderer renderer;
            renderer.render(scene, view, settings);
            const RgbaImage8 image = renderer.readDisplay();
            int checked = 0, dark = 0;
            for (int y = 0; y < kSize; ++y) {
                for (int x = 0; x < kSize; ++x) {
                    const glm::dvec3 p = groundPoint(view, x, y);
                    // The two pixel columns next to the box (0.05 to 0.15 units from its side).
                    if (p.x > 0.55 && p.x < 0.65 && std::abs(p.z) < 0.3) {
                        ++checked;
                        dark += std::abs(int(image.at(x, y)[0]) - shadowLevel) <= 2;
                    }
                }
            }
            CHECK(checked >= 20);
            CHECK(dark == checked);
        }
    }

    TEST_CASE(
        "shadow: a spot light's perspective map shadows what the segment to the light crosses") {
        requireGlContext();
        SceneBuilder builder;
        const MaterialId material = builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f}));
        builder.addMesh(makePlane(kPlaneHalf), material, glm::dvec3(0.0));
        builder.addMesh(makeBox({0.5f, 0.25f, 0.5f}), material, glm::dvec3(0.0, 1.25, 0.0));
        Light light;
        light.type = LightType::Spot;
        light.intensity = 60.0f;
        light.innerConeAngle = 0.6f;
        light.outerConeAngle = 0.7f;
        const glm::dvec3 lightPosition(-1.0, 4.0, 0.3);
        builder.addLight(light, aimAlong(lightPosition, glm::dvec3(0.5, 0.0, 0.0) - lightPosition));
        Camera camera;
        camera.type = Camera::Type::Orthographic;
        camera.xmag = camera.ymag = kPlaneHalf;
        camera.znear = 0.1;
        camera.zfar = 20.0;
        const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.0, 10.0, 0.0),
                                                    glm::dvec3(0.0), glm::dvec3(0.0, 0.0, -1.0));
        Scene scene = builder.finish();
        scene.update(0.0);
        const CameraView view = CameraView::fromNode(scene, cameraNode);
        const PhongLight phong = toPhongLight(light, scene.worldMatrix(scene.lightNodes()[0]));

        // Does the segment from p to the light cross the box grown by `grow` on every side?
        auto blocked = [&](const glm::dvec3& p, double grow) {
            const glm::dvec3 lo(-0.5 - grow, 1.0 - grow, -0.5 - grow),
                hi(0.5 + grow, 1.5 + grow, 0.5 + grow);
            const glm::dvec3 d = lightPosition - p;
            double t0 = 0.0, t1 = 1.0;
            for (int k = 0; k < 3; ++k) {
                const double a = (lo[k] - p[k]) / d[k], b = (hi[k] - p[k]) / d[k];
                t0 = std::max(t0, std::min(a, b));
                t1 = std::min(t1, std::max(a, b));
            }
            return t0 <= t1;
        };
        for (PcfMode pcf : {PcfMode::Hardware2x2, PcfMode::Grid64}) {
            CAPTURE(std::string(toString(pcf)));
            RenderSettings settings = shadowSettings();
            settings.shadows.pcf = pcf;
            Renderer renderer;
            renderer.render(scene, view, settings);
            const RgbaImage8 image = renderer.readDisplay();
            RenderSettings unshadowed = settings;
            unshadowed.shadows.enabled = false;
            renderer.render(scene, view, unshadowed);
            const RgbaImage8 reference = renderer.readDisplay();
            const int ambientOnly = encodeSrgb8(0.1 * 0.7);
            int inside = 0, insideDark = 0, outside = 0, outsideLit = 0;
            for (int y = 0; y < kSize; ++y) {
                for (int x = 0; x < kSize; ++x) {
                    const glm::dvec3 p = groundPoint(view, x, y);
                    const double cosAngle =
                        glm::dot(glm::normalize(p - lightPosition), phong.spotDirection);
                    if (cosAngle < phong.cosInnerCone + 0.01 || std::abs(p.x) > kPlaneHalf - 0.1 ||
                        std::abs(p.z) > kPlaneHalf - 0.1)
                        continue; // only the fully lit disc of the cone
                    if (std::abs(p.x) < 0.75 && std::abs(p.z) < 0.75)
                        continue; // under the box (the camera sees its top)
                    const int red = image.at(x, y)[0];
                    if (blocked(p, -0.12)) {
                        ++inside;
                        insideDark += std::abs(red - ambientOnly) <= 2;
                    } else if (!blocked(p, 0.12)) {
                        ++outside;
                        outsideLit += std::abs(red - int(reference.at(x, y)[0])) <= 2;
                    }
                }
            }
            CHECK(inside > 100);
            CHECK(insideDark == inside);
            CHECK(outside > 1000);
            CHECK(outsideLit == outside);
        }
    }

    TEST_CASE("shadow: an alpha-masked caster shadows only where it is opaque") {
        requireGlContext();
        SceneBuilder builder;
        const MaterialId ground = builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f}));
        builder.addMesh(makePlane(kPlaneHalf), ground, glm::dvec3(0.0));
        Material cutout = matteMaterial({0.7f, 0.7f, 0.7f});
        cutout.alphaMode = AlphaMode::Mask;
        cutout.alphaCutoff = 0.5f;
        // Vertex alpha 0 at x = -1, 1 at x = +1: opaque where x > 0 after the cutoff.
        Primitive slab = makePlane(1.0f);
        slab.colors.clear();
        for (const auto& p : slab.positions)
            slab.colors.push_back(glm::vec4(1.0f, 1.0f, 1.0f, p.x > 0.0f ? 1.0f : 0.0f));
        const NodeId slabNode = builder.addMesh(slab, builder.addMaterial(cutout), glm::dvec3(0.0));
        Light light;
        light.type = LightType::Directional;
        light.intensity = 2.5f;
        builder.addLight(light, aimAlong(glm::dvec3(0.0), glm::dvec3(0.0, -1.0, 0.0)));
        Camera camera;
        camera.type = Camera::Type::Orthographic;
        camera.xmag = camera.ymag = kPlaneHalf;
        camera.znear = 0.1;
        camera.zfar = 20.0;
        const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.0, 10.0, 0.0),
                                                    glm::dvec3(0.0), glm::dvec3(0.0, 0.0, -1.0));
        Scene scene = builder.finish();
        // Face the slab down, one unit up: the camera culls it and sees the ground beneath, the
        // shadow pass (both faces) still draws it.
        Transform flipped;
        flipped.translation = glm::dvec3(0.0, 1.0, 0.0);
        flipped.rotation = glm::angleAxis(glm::radians(180.0), glm::dvec3(0.0, 0.0, 1.0));
        scene.setTransform(slabNode, flipped);
        scene.update(0.0);
        const CameraView view = CameraView::fromNode(scene, cameraNode);
        Renderer renderer;
        renderer.render(scene, view, shadowSettings());
        const RgbaImage8 image = renderer.readDisplay();
        const int shadowLevel = encodeSrgb8(0.1 * 0.7);
        int opaqueSide = 0, opaqueDark = 0, clearSide = 0, clearLit = 0;
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) {
                const glm::dvec3 p = groundPoint(view, x, y);
                if (std::abs(p.z) > 0.8)
                    continue;
                const int red = image.at(x, y)[0];
                // Rotated 180 degrees about Z, the slab's opaque half (model x > 0) lies at x < 0.
                if (p.x < -0.2 && p.x > -0.8) {
                    ++opaqueSide;
                    opaqueDark += std::abs(red - shadowLevel) <= 2;
                } else if (p.x > 0.2 && p.x < 0.8) {
                    ++clearSide;
                    clearLit += red > shadowLevel + 60;
                }
            }
        }
        CHECK(opaqueSide > 200);
        CHECK(opaqueDark == opaqueSide);
        CHECK(clearSide > 200);
        CHECK(clearLit == clearSide);
    }

} // TEST_SUITE
