// Cascaded shadow map math (render/core/ShadowCascades.h; pure math, no context): the practical
// split scheme, the slice spheres, the texel snapping and the atlas lookup.

#include "render/core/ShadowCascades.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace penumbra;

namespace {

// A camera 1.7 m above the ground looking along -Z and a little down, 0.8 rad field of view.
glm::dmat4 streetCamera(const glm::dvec3& eye, double yaw) {
    const glm::dvec3 forward(std::sin(yaw), -0.05, -std::cos(yaw));
    return glm::inverse(glm::lookAt(eye, eye + forward, glm::dvec3(0.0, 1.0, 0.0)));
}

const glm::dmat4 kProjection = glm::perspective(0.8, 16.0 / 9.0, 0.1, 300.0);

Aabb cityBounds() {
    Aabb box;
    box.extend(glm::dvec3(-300.0, 0.0, -300.0));
    box.extend(glm::dvec3(300.0, 40.0, 300.0));
    return box;
}

const glm::dvec3 kSun = glm::normalize(glm::dvec3(0.4, -0.8, 0.3));

} // namespace

TEST_SUITE("render_core") {

    TEST_CASE("cascade splits follow the practical split scheme") {
        const double n = 0.1, f = 300.0;
        for (double lambda : {0.0, 0.5, 0.75, 1.0}) {
            const auto splits = cascadeSplits(n, f, 4, lambda);
            CHECK(splits[0] == n);
            CHECK(splits[4] == doctest::Approx(f));
            for (int i = 1; i < 4; ++i) {
                // Logarithmic end as exp of the interpolated logs, uniform end as a lerp.
                const double logEnd = std::exp(std::log(n) + (std::log(f) - std::log(n)) * i / 4.0);
                const double uniformEnd = n + (f - n) * (i / 4.0);
                CHECK(splits[size_t(i)] ==
                      doctest::Approx(lambda * logEnd + (1.0 - lambda) * uniformEnd));
                CHECK(splits[size_t(i)] > splits[size_t(i) - 1]);
            }
        }
        // lambda 1: each cascade is the same factor deeper than the one before (3000^(1/4)).
        const auto logarithmic = cascadeSplits(n, f, 4, 1.0);
        for (int i = 1; i < 4; ++i)
            CHECK(logarithmic[size_t(i) + 1] / logarithmic[size_t(i)] ==
                  doctest::Approx(std::pow(3000.0, 0.25)));
        // A near plane at 0 (orthographic cameras) still gives increasing, finite splits.
        const auto fromZero = cascadeSplits(0.0, 100.0, 3, 0.75);
        CHECK(fromZero[0] == 0.0);
        CHECK(fromZero[1] > 0.0);
        CHECK(fromZero[2] > fromZero[1]);
        CHECK(fromZero[3] == 100.0);
        // Two cascades leave the unused ends at far.
        const auto two = cascadeSplits(n, f, 2, 0.5);
        CHECK(two[1] == doctest::Approx(0.5 * std::sqrt(n * f) + 0.5 * (n + f) / 2.0));
        CHECK(two[2] == f);
        CHECK(two[3] == f);
        CHECK(two[4] == f);
    }

    TEST_CASE(
        "a slice's sphere holds its eight corners, touches one, and ignores the camera's turn") {
        const double slices[][2] = {{0.1, 2.0}, {2.0, 20.0}, {20.0, 90.0}, {90.0, 300.0}};
        const BoundingSphere straight = frustumSliceSphere(
            streetCamera(glm::dvec3(0.0, 1.7, 0.0), 0.0), kProjection, 20.0, 90.0);
        for (double yaw : {0.0, 0.7, 2.5}) {
            const glm::dmat4 camera = streetCamera(glm::dvec3(13.0, 1.7, -42.0), yaw);
            for (const auto& s : slices) {
                const BoundingSphere sphere = frustumSliceSphere(camera, kProjection, s[0], s[1]);
                double farthest = 0.0;
                for (const glm::dvec3& corner : viewFrustumCorners(camera, kProjection, s[0], s[1]))
                    farthest = std::max(farthest, glm::length(corner - sphere.centre));
                CHECK(farthest <= sphere.radius * (1.0 + 1e-12));
                CHECK(farthest == doctest::Approx(sphere.radius));
                // No larger than the sphere about the slice's mid-depth point on the axis needs.
                const glm::dvec3 middle(camera * glm::dvec4(0.0, 0.0, -(s[0] + s[1]) / 2.0, 1.0));
                double aboutMiddle = 0.0;
                for (const glm::dvec3& corner : viewFrustumCorners(camera, kProjection, s[0], s[1]))
                    aboutMiddle = std::max(aboutMiddle, glm::length(corner - middle));
                CHECK(sphere.radius <= aboutMiddle * (1.0 + 1e-12));
            }
            const BoundingSphere turned = frustumSliceSphere(camera, kProjection, 20.0, 90.0);
            CHECK(turned.radius == doctest::Approx(straight.radius).epsilon(1e-12));
        }
        // A slice as wide as it is deep: the centre sits on the far plane, the far ring decides.
        const glm::dmat4 wide = glm::perspective(2.8, 1.0, 0.1, 10.0);
        const BoundingSphere sphere = frustumSliceSphere(glm::dmat4(1.0), wide, 1.0, 10.0);
        CHECK(sphere.centre.z == doctest::Approx(-10.0));
        CHECK(sphere.radius == doctest::Approx(10.0 * std::tan(1.4) * std::sqrt(2.0)));
    }

    TEST_CASE("each cascade's tile holds its slice with the margin, at a fixed texel size") {
        const int size = 1024, margin = 3;
        const glm::dmat4 camera = streetCamera(glm::dvec3(5.0, 1.7, 10.0), 0.3);
        const ShadowCascades cascades = fitShadowCascades(kSun, cityBounds(), camera, kProjection,
                                                          0.1, 300.0, 4, 0.75, size, margin);
        REQUIRE(cascades.count == 4);
        double previousTexel = 0.0;
        for (int c = 0; c < 4; ++c) {
            const ShadowCascade& cascade = cascades.cascades[size_t(c)];
            CHECK(cascade.nearDepth == cascades.splits[size_t(c)]);
            CHECK(cascade.farDepth == cascades.splits[size_t(c) + 1]);
            // The usable square (tile minus margin plus the snapping texel) is the sphere's.
            const double texel = cascade.projection.texelWorldSize;
            CHECK(texel == doctest::Approx(2.0 * cascade.slice.radius / (size - 2 * (margin + 1))));
            CHECK(texel > previousTexel); // deeper slices, larger texels
            previousTexel = texel;
            const glm::dmat4 toClip = cascade.projection.viewProjection();
            const double limit = 1.0 - 2.0 * margin / size;
            for (const glm::dvec3& corner :
                 viewFrustumCorners(camera, kProjection, cascade.nearDepth, cascade.farDepth)) {
                const glm::dvec4 clip = toClip * glm::dvec4(corner, 1.0);
                CHECK(std::abs(clip.x) <= limit);
                CHECK(std::abs(clip.y) <= limit);
            }
            // Depth holds every caster.
            for (int i = 0; i < 8; ++i) {
                const Aabb b = cityBounds();
                const glm::dvec3 corner(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                                        i & 4 ? b.max.z : b.min.z);
                const glm::dvec4 clip = toClip * glm::dvec4(corner, 1.0);
                CHECK(std::abs(clip.z) < 1.0);
            }
        }
        // The first cascade's texels are far smaller than one map over the whole view's.
        const auto corners = viewFrustumCorners(camera, kProjection, 0.1, 300.0);
        const ShadowProjection single = fitDirectionalShadow(kSun, cityBounds(), corners, size);
        MESSAGE("texel: single map ", single.texelWorldSize, " m, first cascade ",
                cascades.cascades[0].projection.texelWorldSize, " m");
        CHECK(cascades.cascades[0].projection.texelWorldSize <
              single.texelWorldSize / 10.0); // 15x measured
    }

    TEST_CASE("a sub-texel camera move keeps every cascade's texel grid where it was") {
        const int size = 2048;
        const glm::dvec3 eye(3.0, 1.7, -7.0);
        const ShadowCascades before = fitShadowCascades(kSun, cityBounds(), streetCamera(eye, 0.2),
                                                        kProjection, 0.1, 300.0, 4, 0.75, size, 2);
        for (const glm::dvec3& step : {glm::dvec3(0.003, 0.0, 0.001), glm::dvec3(-0.01, 0.0, 0.02),
                                       glm::dvec3(1.37, 0.0, -2.11)}) {
            const ShadowCascades after =
                fitShadowCascades(kSun, cityBounds(), streetCamera(eye + step, 0.2), kProjection,
                                  0.1, 300.0, 4, 0.75, size, 2);
            for (int c = 0; c < 4; ++c) {
                const ShadowCascade& a = before.cascades[size_t(c)];
                const ShadowCascade& b = after.cascades[size_t(c)];
                const double texel = a.projection.texelWorldSize;
                CHECK(b.projection.texelWorldSize == texel);
                CHECK(b.side == a.side);
                // Both origins lie on the same world-anchored grid of whole texels.
                const glm::dvec2 shift = (b.origin - a.origin) / texel;
                CHECK(std::abs(shift.x - std::round(shift.x)) < 1e-6);
                CHECK(std::abs(shift.y - std::round(shift.y)) < 1e-6);
                // A fixed world point lands on the same place within its texel.
                const glm::dvec3 point(1.234, 0.0, -5.678);
                const glm::dvec4 pa = a.projection.viewProjection() * glm::dvec4(point, 1.0);
                const glm::dvec4 pb = b.projection.viewProjection() * glm::dvec4(point, 1.0);
                const double ta = (pa.x * 0.5 + 0.5) * size, tb = (pb.x * 0.5 + 0.5) * size;
                CHECK(std::abs((ta - tb) - std::round(ta - tb)) < 1e-6);
            }
        }
    }

    TEST_CASE("the atlas lookup maps light view to each cascade's tile and depth") {
        const int size = 512;
        const glm::dmat4 camera = streetCamera(glm::dvec3(0.0, 1.7, 0.0), -0.4);
        for (int count : {2, 3, 4}) {
            const ShadowCascades cascades = fitShadowCascades(
                kSun, cityBounds(), camera, kProjection, 0.1, 300.0, count, 0.5, size, 2);
            const double texelOffset = 2.0;
            const CascadeLookup lookup = cascadeLookup(cascades, texelOffset, glm::dvec3(0, 0, -1));
            CHECK(lookup.count == count);
            const CascadeTile layout = cascadeTile(0, count);
            CHECK(layout.columns == 2);
            CHECK(layout.rows == (count + 1) / 2);
            for (int c = 0; c < count; ++c) {
                const ShadowCascade& cascade = cascades.cascades[size_t(c)];
                const CascadeTile tile = cascadeTile(c, count);
                CHECK(lookup.normalOffsets[c] ==
                      doctest::Approx(texelOffset * cascade.projection.texelWorldSize));
                CHECK(lookup.splits[c] == (c + 1 < count ? float(cascade.farDepth)
                                                         : std::numeric_limits<float>::max()));
                // A point of the slice: its clip position in the cascade, then in the atlas.
                const glm::dvec3 point = cascade.slice.centre + glm::dvec3(0.3, -0.2, 0.1);
                const glm::dvec4 clip =
                    cascade.projection.viewProjection() * glm::dvec4(point, 1.0);
                const glm::dvec2 expected((tile.column + clip.x * 0.5 + 0.5) / layout.columns,
                                          (tile.row + clip.y * 0.5 + 0.5) / layout.rows);
                const glm::vec3 lightView(cascade.projection.view * glm::dvec4(point, 1.0));
                const glm::vec4 a = lookup.atlas[size_t(c)];
                const glm::vec2 uv = glm::vec2(lightView) * glm::vec2(a) + glm::vec2(a.z, a.w);
                CHECK(uv.x == doctest::Approx(expected.x).epsilon(1e-5));
                CHECK(uv.y == doctest::Approx(expected.y).epsilon(1e-5));
                const float depth = lightView.z * lookup.depth.x + lookup.depth.y;
                CHECK(depth == doctest::Approx(clip.z * 0.5 + 0.5).epsilon(1e-5));
            }
            // The rotation turns world axes as the light view does.
            const glm::dvec3 axis(0.0, 1.0, 0.0);
            const glm::dvec3 turned = glm::dmat3(cascades.cascades[0].projection.view) * axis;
            CHECK(glm::length(glm::dvec3(lookup.lightRotation * glm::vec3(axis)) - turned) < 1e-6);
        }
    }
}
