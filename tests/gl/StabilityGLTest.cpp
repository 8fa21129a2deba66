// Numerical stability of the main pass at the extremes (docs/stability.md): far from the origin,
// extreme and degenerate scales, broken normals and tangents, sheared transforms, degenerate
// spot cones and light directions, a light inside geometry, zero and huge intensities.

#include "GlTestContext.h"
#include "StabilityHelpers.h"
#include "TestScenes.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

RgbaImageF renderHdr(Renderer& renderer, Scene& scene, NodeId camera,
                     const RenderSettings& settings, FrameStats* stats = nullptr) {
    renderer.forgetScene();
    const FrameStats s = renderer.render(scene, camera, settings);
    if (stats)
        *stats = s;
    return renderer.readUnblurredHdr();
}

// A sphere on a plane next to a box under a directional light, all offset by `offset`, seen by a
// camera at offset + eye.
Scene smallScene(const glm::dvec3& offset, const glm::dvec3& eye, NodeId& cameraNode) {
    SceneBuilder builder;
    const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.6f, 0.4f}));
    builder.addMesh(makeSphere(0.8, 32, 16), id, offset);
    builder.addMesh(makeBox({0.4f, 0.4f, 0.4f}), id, offset + glm::dvec3(1.3, -0.4, 0.3));
    builder.addMesh(makePlane(3.0f), id, offset + glm::dvec3(0.0, -0.8, 0.0));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 3.0f;
    builder.addLight(sun, aimAlong(offset, glm::dvec3(-0.4, -1.0, -0.3)));
    Camera camera;
    camera.yfov = 0.9;
    camera.znear = 0.1;
    camera.zfar = 50.0;
    cameraNode = builder.addCamera(camera, offset + eye, offset);
    return builder.finish();
}

// Centroid x (pixels) of the pixels brighter than half.
double centroidX(const RgbaImageF& image) {
    double sum = 0.0, count = 0.0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (image.at(x, y)[0] > 0.5f) {
                sum += x;
                count += 1.0;
            }
    return count > 0.0 ? sum / count : -1.0;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("stability: a small scene at 1e3, 1e5 and 1e7 units matches it at the origin") {
        requireGlContext();
        Renderer renderer;
        RenderSettings settings = plainSettings(64, 64);
        settings.shadows.enabled = true;
        settings.ambient = glm::vec3(0.03f);
        const glm::dvec3 eye(2.0, 1.5, 4.0);
        const glm::dvec3 direction = glm::normalize(glm::dvec3(1.0, -0.5, 0.7));
        NodeId camera;
        Scene origin = smallScene(glm::dvec3(0.0), eye, camera);
        origin.update(0.0);
        const RgbaImageF reference = renderHdr(renderer, origin, camera, settings);
        REQUIRE(countNonFinite(reference) == 0);
        for (double distance : {1e3, 1e5, 1e7}) {
            Scene far = smallScene(direction * distance, eye, camera);
            far.update(0.0);
            const RgbaImageF image = renderHdr(renderer, far, camera, settings);
            INFO("offset " << distance);
            CHECK(countNonFinite(image) == 0);
            // Equal up to geometry moved by at most one pixel. Measured: 0 without shadows; the
            // shadow map's texel grid is anchored at the world origin, so its phase under the
            // scene (and a soft shadow edge, by under a pixel) changes with the offset.
            const float shifted = maxDifferenceWithinOnePixel(reference, image);
            const float raw = maxAbsDifference(reference, image);
            MESSAGE("offset " << distance << ": beyond a 1-px shift " << shifted << ", raw "
                              << raw);
            CHECK(shifted < 0.02f);
            CHECK(raw < 0.3f);
        }
    }

    TEST_CASE("stability: no vertex jitter in a slow camera move 1e7 units from the origin") {
        requireGlContext();
        // A white slanted square on black; the camera slides 0.01 units (0.15 px) per frame. The
        // centroid of the square moves the same way at the origin and at 1e7: camera-relative
        // matrices take the 1e7 out in double before anything becomes float.
        auto centroids = [](const glm::dvec3& offset) {
            SceneBuilder builder;
            const MaterialId white = builder.addMaterial(unlitMaterial(glm::vec3(1.0f)));
            const NodeId square = builder.addMesh(makeBox({1.0f, 1.0f, 0.01f}), white, offset);
            Camera camera;
            camera.yfov = 0.8;
            camera.znear = 0.1;
            camera.zfar = 100.0;
            const NodeId cameraNode =
                builder.addCamera(camera, offset + glm::dvec3(0, 0, 5), offset);
            Scene scene = builder.finish();
            Transform trs;
            trs.translation = offset;
            trs.rotation = glm::angleAxis(0.5, glm::dvec3(0.0, 0.0, 1.0));
            scene.setTransform(square, trs);
            Renderer renderer;
            std::vector<double> xs;
            for (int frame = 0; frame < 8; ++frame) {
                const glm::dvec3 eye = offset + glm::dvec3(0.01 * frame, 0.0, 5.0);
                scene.setMatrix(cameraNode, glm::inverse(glm::lookAt(eye, eye - glm::dvec3(0, 0, 5),
                                                                     glm::dvec3(0, 1, 0))));
                scene.update(frame / 30.0);
                renderer.render(scene, cameraNode, plainSettings(64, 64));
                const RgbaImageF image = renderer.readUnblurredHdr();
                REQUIRE(countNonFinite(image) == 0);
                xs.push_back(centroidX(image));
            }
            return xs;
        };
        const std::vector<double> atOrigin = centroids(glm::dvec3(0.0));
        const std::vector<double> far = centroids(glm::dvec3(1e7, -1e7, 1e7));
        // One pixel is 2 * 5 * tan(0.4) / 64 = 0.066 units: the square moves 1.06 px left.
        const double expectedShift = 0.07 / (2.0 * 5.0 * std::tan(0.4) / 64.0);
        CHECK(atOrigin.front() - atOrigin.back() == doctest::Approx(expectedShift).epsilon(0.15));
        double jitter = 0.0;
        for (size_t i = 0; i < far.size(); ++i)
            jitter = std::max(jitter, std::abs(far[i] - atOrigin[i]));
        MESSAGE("centroid shift " << atOrigin.front() - atOrigin.back()
                                  << " px, largest difference from the origin run " << jitter);
        for (size_t i = 0; i < far.size(); ++i) {
            INFO("frame " << i);
            CHECK(std::abs(far[i] - atOrigin[i]) < 0.01);
            if (i > 0)
                CHECK(far[i] <= far[i - 1] + 1e-9); // monotonic: the camera only moves right
        }
    }

    TEST_CASE("stability: extreme, non-uniform and negative scales light an ellipsoid exactly") {
        requireGlContext();
        // A unit sphere scaled by s is the ellipsoid |p / s| = 1 with normal p / s^2. An
        // orthographic camera along -Z frames it exactly, so each pixel's expected N.L is known;
        // the rendered diffuse over N.L must be one constant for every scale.
        const glm::dvec3 toLight = glm::normalize(glm::dvec3(0.5, 0.3, 0.8));
        constexpr int kSize = 48;
        Renderer renderer;
        auto ratios = [&](const glm::dvec3& s) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
            builder.addMesh(makeSphere(1.0, 64, 32), id, glm::dvec3(0.0), s);
            Light sun;
            sun.type = LightType::Directional;
            sun.intensity = 2.0f;
            builder.addLight(sun, aimAlong(glm::dvec3(0.0), -toLight));
            Camera camera;
            camera.type = Camera::Type::Orthographic;
            camera.xmag = std::abs(s.x);
            camera.ymag = std::abs(s.y);
            camera.znear = 0.5 * std::abs(s.z);
            camera.zfar = 3.5 * std::abs(s.z);
            const NodeId cameraNode = builder.addCamera(
                camera, glm::dvec3(0.0, 0.0, 2.0 * std::abs(s.z)), glm::dvec3(0.0));
            Scene scene = builder.finish();
            scene.update(0.0);
            const RgbaImageF image =
                renderHdr(renderer, scene, cameraNode, plainSettings(kSize, kSize));
            CHECK(countNonFinite(image) == 0);
            std::vector<double> out;
            for (int y = 0; y < kSize; ++y)
                for (int x = 0; x < kSize; ++x) {
                    const double u = (x + 0.5) / kSize * 2.0 - 1.0,
                                 v = 1.0 - (y + 0.5) / kSize * 2.0;
                    const double r2 = u * u + v * v;
                    if (r2 > 0.7 * 0.7)
                        continue;
                    const glm::dvec3 p(u * std::abs(s.x), v * std::abs(s.y),
                                       std::abs(s.z) * std::sqrt(1.0 - r2));
                    const double nDotL = glm::dot(glm::normalize(p / (s * s)), toLight);
                    if (nDotL > 0.2)
                        out.push_back(image.at(x, y)[0] / nDotL);
                }
            return out;
        };
        const std::vector<double> unit = ratios(glm::dvec3(1.0));
        REQUIRE(unit.size() > 500);
        std::vector<double> sorted = unit;
        std::sort(sorted.begin(), sorted.end());
        const double k = sorted[sorted.size() / 2];
        REQUIRE(k > 0.1);
        // The unit sphere's own spread (its facets against the exact normal).
        double unitWorst = 0.0;
        for (double value : unit)
            unitWorst = std::max(unitWorst, std::abs(value / k - 1.0));
        CHECK(unitWorst < 0.1);
        for (const glm::dvec3& s : {glm::dvec3(1e-6), glm::dvec3(1e6), glm::dvec3(1.0, 1e3, 1e-3),
                                    glm::dvec3(1e-3, 1.0, 1e3), glm::dvec3(-1.0, 1.0, 1.0),
                                    glm::dvec3(-2.0, 0.5, -1.0)}) {
            const std::vector<double> r = ratios(s);
            INFO("scale " << s.x << " " << s.y << " " << s.z);
            REQUIRE(r.size() > 50);
            double worst = 0.0;
            for (double value : r)
                worst = std::max(worst, std::abs(value / k - 1.0));
            MESSAGE("scale " << s.x << " " << s.y << " " << s.z << ": worst " << worst
                             << " (unit sphere " << unitWorst << ")");
            CHECK(worst < unitWorst + 0.01); // measured: no worse than the unit sphere
        }
    }

    TEST_CASE("stability: a zero-scale node is not drawn and leaves no NaN") {
        requireGlContext();
        auto build = [](bool withZero, NodeId& camera) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.6f, 0.4f}));
            builder.addMesh(makeBox({0.5f, 0.5f, 0.5f}), id, glm::dvec3(-0.8, 0, 0));
            if (withZero) {
                builder.addMesh(makeSphere(1.0, 16, 8), id, glm::dvec3(0.8, 0, 0), glm::dvec3(0.0));
                builder.addMesh(makeSphere(1.0, 16, 8), id, glm::dvec3(0.8, 0, 0),
                                glm::dvec3(1.0, 0.0, 1.0));
            }
            Light sun;
            sun.type = LightType::Directional;
            builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(-0.3, -1.0, -0.5)));
            Camera c;
            camera = builder.addCamera(c, glm::dvec3(0, 1, 5), glm::dvec3(0.0));
            return builder.finish();
        };
        Renderer renderer;
        RenderSettings settings = plainSettings(48, 48);
        settings.shadows.enabled = true;
        settings.motionBlur.enabled = true;
        NodeId camera;
        Scene plain = build(false, camera);
        plain.update(0.0);
        const RgbaImageF reference = renderHdr(renderer, plain, camera, settings);
        Scene zero = build(true, camera);
        zero.update(0.0);
        FrameStats stats;
        const RgbaImageF image = renderHdr(renderer, zero, camera, settings, &stats);
        CHECK(stats.drawCount == 1);
        CHECK(countNonFinite(image) == 0);
        CHECK(countNonFinite(renderer.readHdr()) == 0);
        CHECK(maxAbsDifference(image, reference) == 0.0f);
    }

    TEST_CASE("stability: a sheared transform lights like the same plane made by a rotation") {
        requireGlContext();
        // Shear y += x turns the plane y = 0 into y = x (normal (-1, 1, 0) / sqrt 2), the same
        // surface as a 45-degree rotation of the plane stretched by sqrt 2 along x. The model
        // matrix itself would keep the normal at +Y (N.L 0.71 instead of 1).
        auto render = [](const glm::dmat4& matrix) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
            const NodeId plane = builder.addMesh(makePlane(0.7f), id, glm::dvec3(0.0));
            Light sun;
            sun.type = LightType::Directional;
            builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(1.0, -1.0, 0.0)));
            Camera c;
            const NodeId camera = builder.addCamera(c, glm::dvec3(-2.0, 2.0, 3.0), glm::dvec3(0.0));
            Scene scene = builder.finish();
            scene.setMatrix(plane, matrix);
            scene.update(0.0);
            Renderer renderer;
            return renderHdr(renderer, scene, camera, plainSettings(48, 48));
        };
        glm::dmat4 shear(1.0);
        shear[0][1] = 1.0; // column x gains a y component: y' = y + x
        const glm::dmat4 rotation =
            glm::scale(glm::rotate(glm::dmat4(1.0), glm::quarter_pi<double>(), glm::dvec3(0, 0, 1)),
                       glm::dvec3(std::sqrt(2.0), 1.0, 1.0));
        const RgbaImageF sheared = render(shear), rotated = render(rotation);
        CHECK(countNonFinite(sheared) == 0);
        CHECK(maxChannel(rotated, 0) > 0.1f);
        CHECK(maxDifferenceWithinOnePixel(rotated, sheared) < 2e-3f);
    }

    TEST_CASE("stability: zero and NaN normals and tangents fall back to the face normal") {
        requireGlContext();
        // A quad facing +Z, lit at an angle, with a flat normal map; broken vertex data must
        // light it as the intact quad does.
        enum class Broken { None, ZeroNormals, OneNaNNormal, ZeroTangents, NaNTangents };
        auto render = [](Broken broken) {
            SceneBuilder builder;
            Image image;
            image.width = image.height = 1;
            image.pixels = {128, 128, 255, 255};
            builder.scene.images.push_back(image);
            Texture texture;
            texture.image = ImageId{0u};
            builder.scene.textures.push_back(texture);
            Material m = matteMaterial({0.8f, 0.8f, 0.8f});
            m.normalTexture.texture = TextureId{0u};
            const MaterialId id = builder.addMaterial(m);
            Primitive quad;
            quad.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
            quad.normals.assign(4, glm::vec3(0, 0, 1));
            quad.tangents.assign(4, glm::vec4(1, 0, 0, 1));
            quad.texcoords[0] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
            quad.indices = {0, 1, 2, 0, 2, 3};
            for (const auto& v : quad.positions)
                quad.bounds.extend(glm::dvec3(v));
            const float nan = std::numeric_limits<float>::quiet_NaN();
            if (broken == Broken::ZeroNormals)
                quad.normals.assign(4, glm::vec3(0.0f));
            if (broken == Broken::OneNaNNormal)
                quad.normals[2] = glm::vec3(nan);
            if (broken == Broken::ZeroTangents)
                quad.tangents.assign(4, glm::vec4(0, 0, 0, 1));
            if (broken == Broken::NaNTangents)
                quad.tangents.assign(4, glm::vec4(nan, nan, nan, 1));
            builder.addMesh(quad, id, glm::dvec3(0.0));
            Light sun;
            sun.type = LightType::Directional;
            builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(-0.5, -0.3, -1.0)));
            Camera c;
            const NodeId camera = builder.addCamera(c, glm::dvec3(0.3, 0.2, 3.0), glm::dvec3(0.0));
            Scene scene = builder.finish();
            scene.update(0.0);
            Renderer renderer;
            return renderHdr(renderer, scene, camera, plainSettings(32, 32));
        };
        const RgbaImageF intact = render(Broken::None);
        REQUIRE(maxChannel(intact, 0) > 0.1f);
        for (Broken b : {Broken::ZeroNormals, Broken::OneNaNNormal, Broken::ZeroTangents,
                         Broken::NaNTangents}) {
            const RgbaImageF image = render(b);
            INFO("case " << int(b));
            CHECK(countNonFinite(image) == 0);
            // The flat map's texel (128/255 * 2 - 1 = 0.004) tilts the intact normal by 0.3 deg.
            CHECK(maxAbsDifference(image, intact) < 0.01f);
        }
    }

    TEST_CASE("stability: degenerate spot cones and lights along the shadow frustum's up axis") {
        requireGlContext();
        struct Case {
            const char* name;
            float inner, outer;
        };
        const float halfPi = float(std::numbers::pi / 2.0);
        Renderer renderer;
        RenderSettings settings = plainSettings(48, 48);
        settings.shadows.enabled = true;
        for (const Case& c :
             {Case{"inner = outer", 0.5f, 0.5f}, Case{"outer -> 0", 0.0f, 1e-6f},
              Case{"outer = pi/2", 0.0f, halfPi}, Case{"inner = outer = pi/2", halfPi, halfPi}}) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
            builder.addMesh(makePlane(4.0f), id, glm::dvec3(0.0));
            builder.addMesh(makeBox({0.3f, 0.3f, 0.3f}), id, glm::dvec3(0.0, 0.3, 0.0));
            Light spot;
            spot.type = LightType::Spot;
            spot.intensity = 20.0f;
            spot.innerConeAngle = c.inner;
            spot.outerConeAngle = c.outer;
            // Straight down: the spot's direction is the default up axis of a look-at.
            builder.addLight(spot, aimAlong(glm::dvec3(0.0, 2.0, 0.0), glm::dvec3(0.0, -1.0, 0.0)));
            Camera camera;
            const NodeId cameraNode =
                builder.addCamera(camera, glm::dvec3(0.0, 4.0, 3.0), glm::dvec3(0.0));
            Scene scene = builder.finish();
            scene.update(0.0);
            const RgbaImageF image = renderHdr(renderer, scene, cameraNode, settings);
            INFO(c.name);
            CHECK(countNonFinite(image) == 0);
            if (c.outer >= 0.5f) {
                CHECK(maxChannel(image, 0) > 0.5f); // the box top is lit
            } else {
                CHECK(maxChannel(image, 0) < 1e-3f); // a zero cone lights nothing
            }
        }
        // Directional lights straight down and straight up (the look-at's degenerate case).
        for (double sign : {-1.0, 1.0}) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
            builder.addMesh(makePlane(2.0f), id, glm::dvec3(0.0));
            builder.addMesh(makeBox({0.3f, 0.3f, 0.3f}), id, glm::dvec3(0.0, 0.3, 0.0));
            Light sun;
            sun.type = LightType::Directional;
            sun.intensity = 2.0f;
            builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.0, sign, 0.0)));
            Camera camera;
            const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.0, 4.0, 3.0), {});
            Scene scene = builder.finish();
            scene.update(0.0);
            const RgbaImageF image = renderHdr(renderer, scene, cameraNode, settings);
            INFO("sun along y " << sign);
            CHECK(countNonFinite(image) == 0);
            if (sign < 0.0) {
                // Lit plane, and the plane right next to the box (beside its shadow) lit too.
                CHECK(maxChannel(image, 0) > 0.1f);
            } else {
                CHECK(maxChannel(image, 0) == 0.0f); // everything faces away from it
            }
        }
    }

    TEST_CASE("stability: a point light inside a closed box casts no light out of it") {
        requireGlContext();
        auto render = [](bool shadows) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
            builder.addMesh(makePlane(3.0f), id, glm::dvec3(0.0));
            builder.addMesh(makeBox({0.5f, 0.5f, 0.5f}), id, glm::dvec3(0.0, 0.5, 0.0));
            Light point;
            point.type = LightType::Point;
            point.intensity = 10.0f;
            builder.addLight(point, glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.5, 0.0)));
            Camera camera;
            const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.0, 3.0, 4.0), {});
            Scene scene = builder.finish();
            scene.update(0.0);
            Renderer renderer;
            RenderSettings settings = plainSettings(48, 48);
            settings.shadows.enabled = shadows;
            return renderHdr(renderer, scene, cameraNode, settings);
        };
        const RgbaImageF open = render(false), closed = render(true);
        CHECK(countNonFinite(closed) == 0);
        CHECK(maxChannel(open, 0) > 0.2f); // without shadows the plane around the box is lit
        CHECK(maxChannel(closed, 0) < 0.01f * maxChannel(open, 0));
    }

    TEST_CASE("stability: intensity 0 is black and 1e6 clamps at the 16-bit float maximum") {
        requireGlContext();
        Renderer renderer;
        for (float intensity : {0.0f, 1e6f, 1e30f}) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
            builder.addMesh(makePlane(2.0f), id, glm::dvec3(0.0));
            builder.addMesh(makeSphere(0.3, 16, 8), id, glm::dvec3(0.0, 0.3, 0.0));
            Light point;
            point.intensity = intensity;
            builder.addLight(point, glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 1.0, 0.5)));
            Camera camera;
            const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.0, 3.0, 4.0), {});
            Scene scene = builder.finish();
            scene.update(0.0);
            RenderSettings settings = plainSettings(32, 32);
            settings.shadows.enabled = true;
            settings.motionBlur.enabled = true;
            renderer.forgetScene();
            renderer.render(scene, cameraNode, settings);
            const RgbaImageF hdr = renderer.readUnblurredHdr();
            INFO("intensity " << intensity);
            CHECK(countNonFinite(hdr) == 0);
            CHECK(countNonFinite(renderer.readHdr()) == 0);
            if (intensity == 0.0f) {
                CHECK(maxChannel(hdr, 0) == 0.0f);
            } else {
                CHECK(maxChannel(hdr, 0) == 65504.0f); // clamped, not infinite
                const RgbaImage8 display = renderer.readDisplay();
                CHECK(*std::max_element(display.pixels.begin(), display.pixels.end()) == 255);
            }
        }
    }

} // TEST_SUITE

TEST_SUITE("render_core") {

    TEST_CASE("stability: framing looks straight down and up without a degenerate look-at") {
        // lookAt with the view direction along its up vector divides by zero; framing from
        // above or below must still give a finite, orthonormal camera looking at the centre.
        SceneBuilder builder;
        builder.addMesh(makeBox({1.0f, 1.0f, 1.0f}), builder.addMaterial(Material{}), {});
        Scene scene = builder.finish();
        scene.update(0.0);
        for (double y : {1.0, -1.0}) {
            const CameraView view = CameraView::framing(scene, 1.0, glm::dvec3(0.0, y, 0.0));
            INFO("direction y " << y);
            bool finite = true;
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 4; ++r)
                    finite = finite && std::isfinite(view.world[c][r]);
            REQUIRE(finite);
            const glm::dvec3 forward = -glm::dvec3(view.world[2]);
            CHECK(glm::dot(forward, glm::dvec3(0.0, -y, 0.0)) == doctest::Approx(1.0));
            CHECK(glm::length(glm::dvec3(view.world[0])) == doctest::Approx(1.0));
        }
    }

} // TEST_SUITE
