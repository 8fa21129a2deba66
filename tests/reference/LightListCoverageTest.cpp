// The light-list coverage measurement (render/reference/LightListCoverage.h) and the surface
// points it reads (SurfacePoints.h) on a scene with a known answer: a plane seen from above,
// lit by a grid of small ranged point lights just over it and by a sun. Each pixel's point is
// the plane's intersection with the pixel's ray, computed here from the camera's look-at and
// field of view; the lights that reach it are counted here from those points.

#include "../gl/TestScenes.h"

#include "render/reference/LightListCoverage.h"

#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 96;
constexpr double kPlaneHalf = 4.0;
constexpr float kRange = 1.5f;

struct LitPlane {
    Scene scene;
    CameraView camera;
    std::vector<glm::dvec3> lamps; // world positions of the ranged lights
};

LitPlane makeScene() {
    SceneBuilder builder;
    builder.addMesh(makePlane(float(kPlaneHalf)),
                    builder.addMaterial(matteMaterial(glm::vec3(0.8f))), glm::dvec3(0.0));
    LitPlane out;
    Light lamp;
    lamp.type = LightType::Point;
    lamp.range = kRange;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 4; ++j) {
            const glm::dvec3 at(-3.0 + 1.5 * i, 0.5, -2.5 + 1.6 * j);
            builder.addLight(lamp, glm::translate(glm::dmat4(1.0), at));
            out.lamps.push_back(at);
        }
    Light sun;
    sun.type = LightType::Directional;
    builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.2, -1.0, 0.1)));
    Camera camera;
    camera.yfov = 1.1;
    camera.znear = 0.1;
    camera.zfar = 50.0;
    const NodeId cameraNode = builder.addCamera(camera, {0.5, 7.0, 3.5}, {0.0, 0.0, 0.0});
    out.scene = builder.finish();
    out.scene.update(0.0);
    out.camera = CameraView::fromNode(out.scene, cameraNode);
    return out;
}

// Where the ray through pixel (x, y) (rows top to bottom) meets the plane y = 0, in
// camera-relative space; false off the plane.
bool planePoint(const CameraView& camera, int x, int y, glm::dvec3& point) {
    const double t = std::tan(camera.camera.yfov * 0.5);
    const double sx = ((x + 0.5) / kSize * 2.0 - 1.0) * t; // square image: aspect 1
    const double sy = (1.0 - (y + 0.5) / kSize * 2.0) * t;
    const glm::dvec3 origin = camera.position();
    const glm::dvec3 direction = glm::dvec3(camera.world * glm::dvec4(sx, sy, -1.0, 0.0));
    if (direction.y >= 0.0)
        return false;
    const glm::dvec3 world = origin + direction * (-origin.y / direction.y);
    point = world - origin;
    return std::abs(world.x) <= kPlaneHalf && std::abs(world.z) <= kPlaneHalf;
}

} // namespace

TEST_CASE("surface points: each pixel shows the plane where its ray meets it") {
    const LitPlane lit = makeScene();
    const SurfacePoints points = traceSurfacePoints(lit.scene, lit.camera, kSize, kSize);
    REQUIRE(points.points.size() == size_t(kSize * kSize));
    size_t compared = 0, disagreeing = 0;
    double worst = 0.0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::dvec3 expected;
            const bool onPlane = planePoint(lit.camera, x, y, expected);
            const size_t at = points.index(x, y);
            if (onPlane != bool(points.hit[at])) {
                ++disagreeing; // only where the ray passes within a hair of the plane's edge
                continue;
            }
            if (!onPlane)
                continue;
            ++compared;
            worst = std::max(worst, glm::length(glm::dvec3(points.points[at]) - expected));
        }
    CHECK(compared > size_t(kSize * kSize / 2));
    CHECK(disagreeing <= 2);
    CHECK(worst < 1e-4);
    CHECK_THROWS_WITH_AS(traceSurfacePoints(lit.scene, lit.camera, 0, 4),
                         "traceSurfacePoints(): image 0x4: both must be >= 1",
                         std::invalid_argument);
}

TEST_CASE("light-list coverage: reaching lights counted per pixel, none lost by the lists") {
    const LitPlane lit = makeScene();
    const FrameContext frame = makeFrame(lit.scene, lit.camera, kSize, kSize, true);
    REQUIRE(LightClusters::supports(frame));
    const auto lights = frameClusterLights(lit.scene, frame);
    REQUIRE(lights.size() == 21);
    size_t ranged = 0;
    for (const LightClusters::Light& light : lights)
        ranged += light.range > 0.0 ? 1 : 0;
    CHECK(ranged == 20);
    LightClusters clusters;
    clusters.build(frame, lights);
    const SurfacePoints points = traceSurfacePoints(lit.scene, lit.camera, kSize, kSize);
    const LightListCoverage coverage = measureLightLists(clusters, frame, points, lights);

    // The same counts from the analytic points: the sun plus the lamps within range.
    size_t pixels = 0;
    double reachingSum = 0.0;
    uint32_t reachingMax = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::dvec3 p;
            if (!planePoint(lit.camera, x, y, p) || !points.hit[points.index(x, y)])
                continue;
            uint32_t reaching = 1;
            for (const glm::dvec3& lamp : lit.lamps)
                reaching += glm::length(lamp - lit.camera.position() - p) < kRange ? 1 : 0;
            ++pixels;
            reachingSum += reaching;
            reachingMax = std::max(reachingMax, reaching);
        }
    CHECK(coverage.pixels >= pixels);
    CHECK(coverage.pixels <= pixels + 2);
    CHECK(coverage.meanReaching == doctest::Approx(reachingSum / double(pixels)).epsilon(2e-3));
    CHECK(coverage.maxReaching == reachingMax);
    CHECK(reachingMax >= 3); // the lamps' ranges overlap
    CHECK(coverage.missed == 0);
    CHECK(coverage.meanWalked >= coverage.meanReaching);
    CHECK(coverage.maxWalked <= 21);
    size_t histogramPixels = 0;
    for (size_t count : coverage.walkedHistogram)
        histogramPixels += count;
    CHECK(histogramPixels == coverage.pixels);
    // The percentiles, mean and maximum from the histogram by another route: every pixel's
    // count in order, the percentile the order statistic of rank ceil(share x pixels).
    std::vector<uint32_t> walked;
    for (size_t n = 0; n < coverage.walkedHistogram.size(); ++n)
        walked.insert(walked.end(), coverage.walkedHistogram[n], uint32_t(n));
    REQUIRE(walked.size() == coverage.pixels);
    const auto rank = [&](double share) {
        return walked[size_t(std::ceil(share * double(walked.size()))) - 1];
    };
    CHECK(coverage.walkedP50 == rank(0.5));
    CHECK(coverage.walkedP90 == rank(0.9));
    CHECK(coverage.walkedP99 == rank(0.99));
    CHECK(coverage.maxWalked == walked.back());
    double walkedSum = 0.0;
    for (uint32_t n : walked)
        walkedSum += n;
    CHECK(coverage.meanWalked == doctest::Approx(walkedSum / double(walked.size())));
    CHECK(coverage.walkedP50 < coverage.walkedP99); // the lists differ across the plane

    SurfacePoints smaller = traceSurfacePoints(lit.scene, lit.camera, 48, 48);
    CHECK_THROWS_WITH_AS(measureLightLists(clusters, frame, smaller, lights),
                         "measureLightLists(): points 48x48 for a 96x96 frame",
                         std::invalid_argument);
}
