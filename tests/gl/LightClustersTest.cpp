// The clustered light lists' assignment (render/core/LightClusters.h), on the CPU: against a
// brute-force test of every light against every cluster's cell (the exact distance from the
// light to the cell, built independently from the cell's corner points: no light that reaches a
// cell may be missing; none may be listed outside the cell's six planes grown by the margins),
// and for points sampled inside each light's range, the cluster the shader's lookup picks must
// list the light.

#include "render/core/LightClusters.h"

#include "scenegraph/Camera.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

using namespace penumbra;

namespace {

FrameContext clusterFrame(int width, int height) {
    Camera camera;
    camera.yfov = 0.8;
    camera.znear = 0.2;
    camera.zfar = 300.0;
    FrameContext frame;
    frame.width = width;
    frame.height = height;
    frame.reversedZ = true;
    frame.cameraPosition = glm::dvec3(40.0, 1.7, -15.0);
    frame.view =
        glm::lookAt(frame.cameraPosition, frame.cameraPosition + glm::dvec3(0.3, -0.1, -1.0),
                    glm::dvec3(0.0, 1.0, 0.0));
    frame.projection = camera.reversedZProjection(double(width) / height);
    frame.nearPlane = camera.znear;
    frame.farPlane = 250.0;
    return frame;
}

// A cluster's cell in view space: its four side planes through the eye and two depth planes,
// from the cell's corners (pixel edges unprojected at unit depth), `pixels` and `depthMargin`
// wider than the cell.
struct Cell {
    std::array<glm::dvec4, 6> planes; // n . p + d >= 0 inside
};

Cell cellOf(const FrameContext& frame, const LightClusters& clusters, int x, int y, int z,
            double pixels, double depthMargin) {
    const glm::ivec2 tile = clusters.tileSize();
    const double p00 = frame.projection[0][0], p11 = frame.projection[1][1];
    // View-space direction through window point (px, py) at depth 1.
    auto ray = [&](double px, double py) {
        const double nx = 2.0 * px / frame.width - 1.0, ny = 2.0 * py / frame.height - 1.0;
        return glm::dvec3(nx / p00, ny / p11, -1.0);
    };
    const double x0 = x * tile.x - pixels, x1 = (x + 1) * tile.x + pixels;
    const double y0 = y * tile.y - pixels, y1 = (y + 1) * tile.y + pixels;
    const double big = 1e9;
    const bool firstX = x == 0, lastX = x == LightClusters::kTilesX - 1;
    const bool firstY = y == 0, lastY = y == LightClusters::kTilesY - 1;
    // Side planes through the eye containing two corner rays; oriented towards the cell centre.
    const glm::dvec3 centre = ray(0.5 * (x0 + x1), 0.5 * (y0 + y1));
    auto side = [&](glm::dvec3 a, glm::dvec3 b, bool open) {
        glm::dvec3 n = glm::normalize(glm::cross(a, b));
        if (glm::dot(n, centre) < 0.0)
            n = -n;
        return open ? glm::dvec4(0.0, 0.0, 0.0, big) : glm::dvec4(n, 0.0);
    };
    Cell cell;
    cell.planes[0] = side(ray(x0, y0), ray(x0, y1), firstX);
    cell.planes[1] = side(ray(x1, y0), ray(x1, y1), lastX);
    cell.planes[2] = side(ray(x0, y0), ray(x1, y0), firstY);
    cell.planes[3] = side(ray(x0, y1), ray(x1, y1), lastY);
    // Depth planes: depth = -z between the slice bounds (the first from the eye, the last to
    // infinity).
    const double n = frame.nearPlane, f = frame.farPlane;
    const double low = n * std::pow(f / n, double(z) / LightClusters::kSlices);
    const double high = n * std::pow(f / n, double(z + 1) / LightClusters::kSlices);
    cell.planes[4] = z == 0 ? glm::dvec4(0.0, 0.0, -1.0, 0.0) // in front of the eye
                            : glm::dvec4(0.0, 0.0, -1.0, -low * (1.0 - depthMargin));
    cell.planes[5] = z == LightClusters::kSlices - 1
                         ? glm::dvec4(0.0, 0.0, 0.0, big)
                         : glm::dvec4(0.0, 0.0, 1.0, high * (1.0 + depthMargin));
    return cell;
}

bool sphereTouches(const Cell& cell, glm::dvec3 centre, double radius) {
    return std::all_of(cell.planes.begin(), cell.planes.end(), [&](const glm::dvec4& plane) {
        return glm::dot(glm::dvec3(plane), centre) + plane.w >= -radius;
    });
}

// A cluster's cell as its eight corners in view space (index ix + 2 iy + 4 iz): the tile's
// pixel rectangle at the slice's two depths (the first slice from the eye, the last to 1e6).
std::array<glm::dvec3, 8> cornersOf(const FrameContext& frame, const LightClusters& clusters, int x,
                                    int y, int z) {
    const glm::ivec2 tile = clusters.tileSize();
    const double p00 = frame.projection[0][0], p11 = frame.projection[1][1];
    const double n = frame.nearPlane, f = frame.farPlane;
    const double depths[2] = {z == 0 ? 0.0
                                     : n * std::pow(f / n, double(z) / LightClusters::kSlices),
                              z == LightClusters::kSlices - 1
                                  ? 1e6
                                  : n * std::pow(f / n, double(z + 1) / LightClusters::kSlices)};
    std::array<glm::dvec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        const double px = (x + (i & 1)) * tile.x, py = (y + ((i >> 1) & 1)) * tile.y;
        const double nx = 2.0 * px / frame.width - 1.0, ny = 2.0 * py / frame.height - 1.0;
        corners[size_t(i)] = depths[i >> 2] * glm::dvec3(nx / p00, ny / p11, -1.0);
    }
    return corners;
}

double segmentDistance(glm::dvec3 p, glm::dvec3 a, glm::dvec3 b) {
    const glm::dvec3 ab = b - a;
    const double length2 = glm::dot(ab, ab);
    const double t = length2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    return glm::length(p - (a + t * ab));
}

// The exact distance from p to the convex cell (0 inside): outside, the distance to the
// nearest face, a planar quad (its plane when p projects inside it, else its edges).
double cellDistance(const std::array<glm::dvec3, 8>& c, glm::dvec3 p) {
    static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                         {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 5, 7, 6}};
    glm::dvec3 centroid(0.0);
    for (const glm::dvec3& corner : c)
        centroid += corner / 8.0;
    bool inside = true;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& face : kFaces) {
        const glm::dvec3 q[4] = {c[size_t(face[0])], c[size_t(face[1])], c[size_t(face[2])],
                                 c[size_t(face[3])]};
        for (int k = 0; k < 4; ++k)
            nearest = std::min(nearest, segmentDistance(p, q[k], q[(k + 1) % 4]));
        // Newell's normal: also right for the first slice's side faces, triangles whose two
        // near corners are both the eye.
        glm::dvec3 normal(0.0);
        for (int k = 0; k < 4; ++k)
            normal += glm::cross(q[k], q[(k + 1) % 4]);
        if (glm::length(normal) < 1e-12)
            continue; // collapsed to a point (the first slice's near face): its edges cover it
        normal = glm::normalize(normal);
        const glm::dvec3 anchor = q[2]; // never the eye
        if (glm::dot(normal, centroid - anchor) > 0.0)
            normal = -normal; // outwards
        const double height = glm::dot(normal, p - anchor);
        inside = inside && height <= 0.0;
        const glm::dvec3 projected = p - height * normal;
        // Inside the quad: on the same side of all four edges (either winding).
        bool left = true, right = true;
        for (int k = 0; k < 4; ++k) {
            const glm::dvec3 edge = q[(k + 1) % 4] - q[k];
            const double side = glm::dot(glm::cross(edge, projected - q[k]), normal);
            const double tolerance = 1e-9 * glm::dot(edge, edge);
            left = left && side >= -tolerance;
            right = right && side <= tolerance;
        }
        const bool within = left || right;
        if (within)
            nearest = std::min(nearest, std::abs(height));
    }
    return inside ? 0.0 : nearest;
}

bool inList(std::span<const uint32_t> lights, uint32_t light) {
    return std::find(lights.begin(), lights.end(), light) != lights.end();
}

// In the cluster's list or in the unranged one (which every cluster reads).
bool listed(const LightClusters& clusters, int cluster, uint32_t light) {
    return inList(clusters.clusterLights(cluster), light) || inList(clusters.globalLights(), light);
}

std::vector<LightClusters::Light> randomLights(const FrameContext& frame, size_t count) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const glm::dmat4 toWorld = glm::inverse(frame.view);
    std::vector<LightClusters::Light> lights;
    for (size_t i = 0; i < count; ++i) {
        // Mostly in front of the camera, some behind, beside and across the eye; every fifth
        // unranged.
        const double depth = 0.5 + 60.0 * (0.5 + 0.5 * unit(random)) * (i % 7 == 0 ? -0.2 : 1.0);
        const glm::dvec3 view(unit(random) * depth, unit(random) * 0.6 * depth, -depth);
        const glm::dvec3 world = glm::dvec3(toWorld * glm::dvec4(view, 1.0));
        LightClusters::Light light;
        light.position = world - frame.cameraPosition;
        light.range = i % 5 == 4 ? 0.0 : 0.5 + 12.0 * (0.5 + 0.5 * unit(random));
        lights.push_back(light);
    }
    return lights;
}

} // namespace

TEST_SUITE("render_core") {

    TEST_CASE("light clusters: assignment matches a brute-force sphere/cell distance test") {
        for (glm::ivec2 size : {glm::ivec2(160, 90), glm::ivec2(1280, 720), glm::ivec2(101, 67)}) {
            CAPTURE(size.x);
            const FrameContext frame = clusterFrame(size.x, size.y);
            REQUIRE(LightClusters::supports(frame));
            const auto lights = randomLights(frame, 300);
            LightClusters clusters;
            clusters.build(frame, lights);
            // The unranged lights, in order, and no light in both kinds of list.
            std::vector<uint32_t> unranged;
            for (uint32_t i = 0; i < lights.size(); ++i)
                if (!(lights[i].range > 0.0))
                    unranged.push_back(i);
            const auto global = clusters.globalLights();
            CHECK(std::vector<uint32_t>(global.begin(), global.end()) == unranged);
            const glm::dmat4 view = frame.view * frame.fromCameraRelative();
            size_t missing = 0, extra = 0, assigned = 0, tight = 0;
            for (int z = 0; z < LightClusters::kSlices; ++z)
                for (int y = 0; y < LightClusters::kTilesY; ++y)
                    for (int x = 0; x < LightClusters::kTilesX; ++x) {
                        const int cluster =
                            (z * LightClusters::kTilesY + y) * LightClusters::kTilesX + x;
                        const auto list = clusters.clusterLights(cluster);
                        CHECK(std::is_sorted(list.begin(), list.end()));
                        for (uint32_t light : list)
                            CHECK_FALSE(inList(clusters.globalLights(), light));
                        const Cell exact = cellOf(frame, clusters, x, y, z, 0.0, 0.0);
                        const auto corners = cornersOf(frame, clusters, x, y, z);
                        const Cell loose = cellOf(frame, clusters, x, y, z, 2.0, 2e-3);
                        for (uint32_t i = 0; i < lights.size(); ++i) {
                            if (!(lights[i].range > 0.0))
                                continue;
                            const glm::dvec3 c =
                                glm::dvec3(view * glm::dvec4(lights[i].position, 1.0));
                            const bool assignedHere = inList(list, i);
                            assigned += assignedHere ? 1 : 0;
                            // The planes first: a sphere wholly outside one misses the cell.
                            const bool touches = sphereTouches(exact, c, lights[i].range) &&
                                                 cellDistance(corners, c) <= lights[i].range;
                            tight += touches ? 1 : 0;
                            missing += touches && !listed(clusters, cluster, i) ? 1 : 0;
                            // Spheres across the eye's plane go to every tile of their slices.
                            if (c.z + lights[i].range * 1.001 < 0.0)
                                extra +=
                                    assignedHere &&
                                            !sphereTouches(loose, c, lights[i].range * 1.001 + 1e-3)
                                        ? 1
                                        : 0;
                        }
                    }
            CHECK(missing == 0);
            CHECK(extra == 0);
            CHECK(tight > 1000); // the test exercises many pairs
            CHECK(assigned >= tight);
            // The box test lists within 5% of the pairs the exact distance finds (2% here).
            CHECK(double(assigned) <= 1.05 * double(tight));
        }
    }

    TEST_CASE("light clusters: every point in a light's range finds the light in its cluster") {
        const FrameContext frame = clusterFrame(1280, 720);
        const auto lights = randomLights(frame, 200);
        LightClusters clusters;
        clusters.build(frame, lights);
        const glm::dmat4 viewProjection =
            frame.projection * frame.view * frame.fromCameraRelative();
        std::mt19937 random(11);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        size_t tested = 0, lost = 0;
        for (uint32_t i = 0; i < lights.size(); ++i) {
            if (!(lights[i].range > 0.0))
                continue;
            for (int sample = 0; sample < 400; ++sample) {
                glm::dvec3 offset(unit(random), unit(random), unit(random));
                if (glm::length(offset) > 1.0)
                    continue;
                const glm::dvec3 p = lights[i].position + offset * lights[i].range;
                const glm::dvec4 clip = viewProjection * glm::dvec4(p, 1.0);
                // Only points the camera rasterises (inside the clip volume).
                if (clip.w <= frame.nearPlane || std::abs(clip.x) > clip.w ||
                    std::abs(clip.y) > clip.w)
                    continue;
                const glm::dvec2 pixel((clip.x / clip.w * 0.5 + 0.5) * frame.width,
                                       (clip.y / clip.w * 0.5 + 0.5) * frame.height);
                const double depth = glm::dot(p, clusters.viewForward());
                ++tested;
                lost += listed(clusters, clusters.clusterAt(pixel, depth), i) ? 0 : 1;
            }
        }
        CHECK(tested > 5000);
        CHECK(lost == 0);
    }

    TEST_CASE("light clusters: a light that reaches every cluster is listed once") {
        const FrameContext frame = clusterFrame(320, 180);
        std::vector<LightClusters::Light> lights(3);
        lights[0].position = glm::dvec3(0.0, 3.0, 0.0); // above the camera, reaching past far
        lights[0].range = 1000.0;
        lights[1].position = glm::dvec3(0.0, 0.0, 0.0);   // unranged
        lights[2].position = glm::dvec3(5.0, 0.0, -30.0); // on screen
        lights[2].range = 5.0;
        LightClusters clusters;
        clusters.build(frame, lights);
        const auto global = clusters.globalLights();
        CHECK(std::vector<uint32_t>(global.begin(), global.end()) == std::vector<uint32_t>{0, 1});
        size_t withSmall = 0, reachedBySmall = 0;
        const glm::dvec3 small = glm::dvec3(frame.view * frame.fromCameraRelative() *
                                            glm::dvec4(lights[2].position, 1.0));
        for (int z = 0; z < LightClusters::kSlices; ++z)
            for (int y = 0; y < LightClusters::kTilesY; ++y)
                for (int x = 0; x < LightClusters::kTilesX; ++x) {
                    const auto list = clusters.clusterLights(
                        (z * LightClusters::kTilesY + y) * LightClusters::kTilesX + x);
                    CHECK((list.empty() || (list.size() == 1 && list[0] == 2)));
                    withSmall += list.size();
                    reachedBySmall +=
                        cellDistance(cornersOf(frame, clusters, x, y, z), small) <= 5.0 ? 1 : 0;
                }
        // A 5 m sphere 30 m away reaches a few dozen clusters; the box test lists at most a
        // fifth more than its exact distance to the cells.
        CHECK(reachedBySmall > 10);
        CHECK(withSmall >= reachedBySmall);
        CHECK(withSmall <= reachedBySmall + reachedBySmall / 5);
        CHECK(clusters.data().size() == size_t(2 * LightClusters::kClusterCount) + 2 + withSmall);
    }

    TEST_CASE("light clusters: a light beside the screen reaches no cluster") {
        // The edge tiles end at the screen: a sphere off its left side, at the depth of the
        // walls beside a street camera, is listed nowhere (an open edge tile took it).
        const FrameContext frame = clusterFrame(320, 180);
        const glm::dmat4 toWorld = glm::inverse(frame.view * frame.fromCameraRelative());
        std::vector<LightClusters::Light> lights(2);
        lights[0].position = glm::dvec3(toWorld * glm::dvec4(-20.0, 0.0, -10.0, 1.0));
        lights[0].range = 5.0;
        lights[1].position = glm::dvec3(toWorld * glm::dvec4(0.0, 0.0, -10.0, 1.0));
        lights[1].range = 5.0; // in front: listed
        LightClusters clusters;
        clusters.build(frame, lights);
        size_t beside = 0, ahead = 0;
        for (int cluster = 0; cluster < LightClusters::kClusterCount; ++cluster) {
            beside += inList(clusters.clusterLights(cluster), 0) ? 1 : 0;
            ahead += inList(clusters.clusterLights(cluster), 1) ? 1 : 0;
        }
        CHECK(beside == 0);
        CHECK(ahead > 0);
        CHECK(clusters.globalCount() == 0);
    }

    TEST_CASE("light clusters: the spheres hold each light's float position and grown range") {
        const FrameContext frame = clusterFrame(160, 90);
        std::vector<LightClusters::Light> lights(4);
        lights[0].position = glm::dvec3(glm::vec3(1.25f, -0.5f, -7.0f));
        lights[0].range = 4.0;
        lights[1].position = glm::dvec3(0.3, 0.7, 0.1); // unranged
        lights[2].position = glm::dvec3(glm::vec3(-3.0f, 2.0f, -30.0f));
        lights[2].range = 10.0;
        lights[3].position = glm::dvec3(0.0, 0.0, -5.0);
        lights[3].range = 1e30; // its square is past float: never skipped
        LightClusters clusters;
        clusters.build(frame, lights);
        const auto& spheres = clusters.spheres();
        REQUIRE(spheres.size() == 4);
        CHECK(spheres[3].w == -1.0f);
        CHECK(glm::vec3(spheres[0]) == glm::vec3(1.25f, -0.5f, -7.0f));
        CHECK(spheres[0].w == doctest::Approx(16.032016).epsilon(1e-6)); // (4 * 1.001)^2
        CHECK(spheres[1].w == -1.0f);
        CHECK(glm::vec3(spheres[2]) == glm::vec3(-3.0f, 2.0f, -30.0f));
        CHECK(spheres[2].w == doctest::Approx(100.2001).epsilon(1e-6));
    }

    TEST_CASE("light clusters: orthographic frames are not clustered") {
        FrameContext frame = clusterFrame(64, 64);
        CHECK(LightClusters::supports(frame));
        Camera ortho;
        ortho.type = Camera::Type::Orthographic;
        ortho.xmag = ortho.ymag = 5.0;
        ortho.znear = 0.1;
        ortho.zfar = 100.0;
        frame.projection = ortho.projection(1.0);
        CHECK_FALSE(LightClusters::supports(frame));
    }
}
