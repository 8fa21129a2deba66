// The Embree shadow reference on a scene with a known answer: a box floating over a plane, lit
// by a directional and by a spot light. The shadow on the plane is the box's corners projected
// along the light rays (a convex polygon); every pixel whose centre sees the plane must be
// classified as that polygon says, except where the centre lies within a hair of its edge.

#include "../gl/TestScenes.h"

#include "render/reference/ShadowReference.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;
constexpr glm::dvec3 kBoxCentre{0.3, 1.5, -0.2};
constexpr glm::dvec3 kBoxHalf{0.6, 0.5, 0.4};
constexpr double kPlaneHalf = 4.0;

struct BoxOverPlane {
    Scene scene;
    CameraView camera;
};

BoxOverPlane makeScene() {
    SceneBuilder builder;
    const MaterialId grey = builder.addMaterial(matteMaterial(glm::vec3(0.8f)));
    builder.addMesh(makePlane(float(kPlaneHalf)), grey, glm::dvec3(0.0));
    builder.addMesh(makeBox(glm::vec3(kBoxHalf)), grey, kBoxCentre);
    Camera camera;
    camera.yfov = 1.1;
    camera.znear = 0.1;
    const NodeId cameraNode =
        builder.addCamera(camera, {0.5, 7.0, 3.5}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0});
    BoxOverPlane out{builder.finish(), {}};
    out.scene.update(0.0);
    out.camera = CameraView::fromNode(out.scene, cameraNode);
    return out;
}

// The primary ray through a pixel centre, computed here from the camera's look-at and field of
// view (not from the projection matrix the reference inverts).
void pixelRay(const CameraView& camera, int x, int y, glm::dvec3& origin, glm::dvec3& direction) {
    const double t = std::tan(camera.camera.yfov * 0.5);
    const double sx = ((x + 0.5) / kSize * 2.0 - 1.0) * t; // square image: aspect 1
    const double sy = (1.0 - (y + 0.5) / kSize * 2.0) * t;
    origin = camera.position();
    direction = glm::normalize(glm::dvec3(camera.world * glm::dvec4(sx, sy, -1.0, 0.0)));
}

// Slab test against the box; the entry distance, if any.
std::optional<double> hitBox(const glm::dvec3& o, const glm::dvec3& d) {
    const glm::dvec3 lo = kBoxCentre - kBoxHalf, hi = kBoxCentre + kBoxHalf;
    double t0 = 0.0, t1 = 1e30;
    for (int a = 0; a < 3; ++a) {
        const double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        t0 = std::max(t0, std::min(ta, tb));
        t1 = std::min(t1, std::max(ta, tb));
    }
    if (t0 > t1)
        return std::nullopt;
    return t0;
}

using Point2 = glm::dvec2; // (x, z) on the plane

double cross2(const Point2& o, const Point2& a, const Point2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Andrew's monotone chain: the convex hull, counter-clockwise.
std::vector<Point2> convexHull(std::vector<Point2> points) {
    std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) {
        return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    std::vector<Point2> hull(2 * points.size());
    size_t k = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        while (k >= 2 && cross2(hull[k - 2], hull[k - 1], points[i]) <= 0)
            --k;
        hull[k++] = points[i];
    }
    for (size_t i = points.size() - 1, t = k + 1; i > 0; --i) {
        while (k >= t && cross2(hull[k - 2], hull[k - 1], points[i - 1]) <= 0)
            --k;
        hull[k++] = points[i - 1];
    }
    hull.resize(k - 1);
    return hull;
}

bool inside(const std::vector<Point2>& hull, const Point2& p) {
    for (size_t i = 0; i < hull.size(); ++i)
        if (cross2(hull[i], hull[(i + 1) % hull.size()], p) < 0)
            return false;
    return true;
}

double distanceToEdge(const std::vector<Point2>& hull, const Point2& p) {
    double best = 1e30;
    for (size_t i = 0; i < hull.size(); ++i) {
        const Point2 a = hull[i], b = hull[(i + 1) % hull.size()];
        const double s = std::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0, 1.0);
        best = std::min(best, glm::length(p - (a + (b - a) * s)));
    }
    return best;
}

std::vector<glm::dvec3> boxCorners() {
    std::vector<glm::dvec3> corners;
    for (int i = 0; i < 8; ++i)
        corners.push_back(kBoxCentre +
                          kBoxHalf * glm::dvec3(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
    return corners;
}

struct Tally {
    int planePixels = 0, shadowedPixels = 0, edgePixels = 0, wrong = 0;
    int boxPixels = 0, boxWrong = 0, emptyPixels = 0, emptyWrong = 0;
};

// Checks every pixel of light 0 against the footprint; `reaches` says whether the light can
// shine on a plane point at all (spot cone), `edgeBand` is the excluded distance to the edge.
Tally checkFootprint(const BoxOverPlane& s, const ShadowReference& ref,
                     const std::vector<Point2>& footprint, double edgeBand) {
    Tally tally;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            glm::dvec3 o, d;
            pixelRay(s.camera, x, y, o, d);
            const float visible = ref.visibilityAt(0, x, y);
            const double tPlane = -o.y / d.y;
            const glm::dvec3 onPlane = o + d * tPlane;
            const bool planeHit =
                d.y < 0 && std::abs(onPlane.x) < kPlaneHalf && std::abs(onPlane.z) < kPlaneHalf;
            const std::optional<double> tBox = hitBox(o, d);
            if (tBox && (!planeHit || *tBox < tPlane)) {
                // The box's faces: nothing lies between them and the lights.
                ++tally.boxPixels;
                if (ref.nDotLAt(0, x, y) > 0.05f && visible != 1.0f)
                    ++tally.boxWrong;
                continue;
            }
            if (!planeHit) {
                ++tally.emptyPixels;
                if (visible != -1.0f || ref.nDotLAt(0, x, y) != -2.0f)
                    ++tally.emptyWrong;
                continue;
            }
            const Point2 p(onPlane.x, onPlane.z);
            if (std::abs(onPlane.x) > kPlaneHalf - edgeBand ||
                std::abs(onPlane.z) > kPlaneHalf - edgeBand ||
                distanceToEdge(footprint, p) < edgeBand) {
                ++tally.edgePixels;
                continue;
            }
            ++tally.planePixels;
            const bool shadowed = inside(footprint, p);
            tally.shadowedPixels += shadowed ? 1 : 0;
            if (visible != (shadowed ? 0.0f : 1.0f))
                ++tally.wrong;
        }
    }
    return tally;
}

} // namespace

TEST_CASE("Embree reference: a box's shadow under a directional light is its parallel projection") {
    BoxOverPlane s = makeScene();
    const glm::dvec3 shine = glm::normalize(glm::dvec3(0.35, -1.0, 0.25));
    Light sun;
    sun.type = LightType::Directional;
    const std::vector<PhongLight> lights = {toPhongLight(sun, aimAlong(glm::dvec3(0.0), shine))};

    const ShadowReference ref = traceShadowReference(s.scene, s.camera, kSize, kSize, lights);
    REQUIRE(ref.lightCount == 1);
    CHECK(ref.primaryRays == size_t(kSize) * kSize);

    std::vector<Point2> projected;
    for (const glm::dvec3& c : boxCorners()) {
        const glm::dvec3 p = c - shine * (c.y / shine.y); // along the light onto y = 0
        projected.emplace_back(p.x, p.z);
    }
    const Tally t = checkFootprint(s, ref, convexHull(projected), 1e-3);
    MESSAGE("plane ", t.planePixels, " (shadowed ", t.shadowedPixels, "), edge band ", t.edgePixels,
            ", box ", t.boxPixels, ", empty ", t.emptyPixels);
    CHECK(t.shadowedPixels > 200); // the footprint is really in view
    CHECK(t.planePixels > 8000);
    CHECK(t.edgePixels < 20); // a 1e-3 band holds only pixels right on the edge
    CHECK(t.wrong == 0);
    CHECK(t.boxPixels > 200);
    CHECK(t.boxWrong == 0);
    CHECK(t.emptyPixels > 100);
    CHECK(t.emptyWrong == 0);

    // N.L on the plane is the light's elevation.
    int planeFacing = 0, wrongFacing = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            glm::dvec3 o, d;
            pixelRay(s.camera, x, y, o, d);
            const glm::dvec3 p = o + d * (-o.y / d.y);
            if (hitBox(o, d) || std::abs(p.x) > kPlaneHalf - 0.05 ||
                std::abs(p.z) > kPlaneHalf - 0.05)
                continue;
            ++planeFacing;
            if (std::abs(ref.nDotLAt(0, x, y) + shine.y) > 1e-5)
                ++wrongFacing;
        }
    CHECK(planeFacing > 8000);
    CHECK(wrongFacing == 0);
}

TEST_CASE("Embree reference: a box's shadow under a spot light is its central projection") {
    BoxOverPlane s = makeScene();
    const glm::dvec3 position(-1.2, 5.0, 0.8);
    Light spot;
    spot.type = LightType::Spot;
    spot.outerConeAngle = 0.6f;
    spot.innerConeAngle = 0.3f;
    const glm::dvec3 axis = glm::normalize(kBoxCentre - position);
    const std::vector<PhongLight> lights = {toPhongLight(spot, aimAlong(position, axis))};

    const ShadowReference ref = traceShadowReference(s.scene, s.camera, kSize, kSize, lights);
    std::vector<Point2> projected;
    for (const glm::dvec3& c : boxCorners()) {
        const glm::dvec3 p = position + (c - position) * (position.y / (position.y - c.y));
        projected.emplace_back(p.x, p.z);
    }
    const Tally t = checkFootprint(s, ref, convexHull(projected), 1e-3);
    MESSAGE("plane ", t.planePixels, " (shadowed ", t.shadowedPixels, "), edge band ",
            t.edgePixels);
    CHECK(t.shadowedPixels > 200);
    CHECK(t.edgePixels < 20);
    CHECK(t.wrong == 0);
    CHECK(t.boxWrong == 0);
    CHECK(t.emptyWrong == 0);

    // Outside the outer cone the light cannot shine: N.L is 0 there, and > 0 well inside.
    int outside = 0, insideCone = 0, wrongCone = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            glm::dvec3 o, d;
            pixelRay(s.camera, x, y, o, d);
            const glm::dvec3 p = o + d * (-o.y / d.y);
            if (hitBox(o, d) || std::abs(p.x) > kPlaneHalf || std::abs(p.z) > kPlaneHalf)
                continue;
            const double angle = std::acos(glm::dot(glm::normalize(p - position), axis));
            if (std::abs(angle - spot.outerConeAngle) < 1e-4)
                continue;
            const bool in = angle < spot.outerConeAngle;
            (in ? insideCone : outside)++;
            if (in != (ref.nDotLAt(0, x, y) > 0.0f))
                ++wrongCone;
        }
    }
    CHECK(outside > 1000);
    CHECK(insideCone > 1000);
    CHECK(wrongCone == 0);
}

TEST_CASE("Embree reference: sub-pixel rays give fractional visibility only at shadow edges") {
    BoxOverPlane s = makeScene();
    Light sun;
    sun.type = LightType::Directional;
    const std::vector<PhongLight> lights = {
        toPhongLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.35, -1.0, 0.25)))};
    const ShadowReference centre = traceShadowReference(s.scene, s.camera, kSize, kSize, lights);
    const ShadowReference fine =
        traceShadowReference(s.scene, s.camera, kSize, kSize, lights, {.samplesPerAxis = 4});
    CHECK(fine.primaryRays == size_t(kSize) * kSize * 16);
    int fractional = 0, fractionalAtEdge = 0;
    for (int y = 1; y < kSize - 1; ++y) {
        for (int x = 1; x < kSize - 1; ++x) {
            const float v = fine.visibilityAt(0, x, y);
            if (v <= 0.0f || v >= 1.0f)
                continue;
            ++fractional;
            // An edge pixel: its centre-sampled neighbourhood holds both classes (or geometry
            // and background, at silhouettes).
            float lo = 2.0f, hi = -2.0f;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    lo = std::min(lo, centre.visibilityAt(0, x + dx, y + dy));
                    hi = std::max(hi, centre.visibilityAt(0, x + dx, y + dy));
                }
            if (lo < hi)
                ++fractionalAtEdge;
        }
    }
    CHECK(fractional > 50);
    CHECK(fractionalAtEdge == fractional);
}

TEST_CASE("Embree reference: bad image sizes are refused with the values named") {
    BoxOverPlane s = makeScene();
    CHECK_THROWS_WITH_AS(traceShadowReference(s.scene, s.camera, 0, 16, {}),
                         "traceShadowReference(): image 0x16 with 1 samples per axis: all must "
                         "be >= 1",
                         std::invalid_argument);
}
