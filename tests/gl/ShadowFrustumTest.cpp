// Light-space frustum fitting (pure math, no context).

#include "render/core/ShadowFrustum.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace penumbra;

namespace {

glm::dvec3 toNdc(const glm::dmat4& m, const glm::dvec3& p) {
    glm::dvec4 c = m * glm::dvec4(p, 1.0);
    return glm::dvec3(c) / c.w;
}

bool insideNdc(const glm::dvec3& n, double slack = 1e-9) {
    return std::abs(n.x) <= 1 + slack && std::abs(n.y) <= 1 + slack && std::abs(n.z) <= 1 + slack;
}

} // namespace

TEST_SUITE("render_core") {

    TEST_CASE("directional shadow frustum holds every caster and snaps to whole texels") {
        Aabb casters;
        casters.extend(glm::dvec3(-3.0, 0.0, -3.0));
        casters.extend(glm::dvec3(3.0, 2.0, 3.0));
        const glm::dvec3 direction = glm::normalize(glm::dvec3(1.0, -2.0, 0.5));
        const ShadowProjection p = fitDirectionalShadow(direction, casters, {}, 1024);
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 corner(i & 1 ? 3.0 : -3.0, i & 2 ? 2.0 : 0.0, i & 4 ? 3.0 : -3.0);
            CHECK(insideNdc(toNdc(p.viewProjection(), corner), 1e-6));
        }
        // The extent is a power of two, and the window's origin a whole number of texels.
        const double size = 2.0 / p.projection[0][0];
        CHECK(std::exp2(std::round(std::log2(size))) == doctest::Approx(size));
        CHECK(p.texelWorldSize == doctest::Approx(size / 1024));
        const double left = (-1.0 - p.projection[3][0]) / p.projection[0][0];
        CHECK(std::abs(left / p.texelWorldSize - std::round(left / p.texelWorldSize)) < 1e-6);
    }

    TEST_CASE("directional shadow frustum shrinks to the camera's view and keeps its grid") {
        Aabb casters;
        casters.extend(glm::dvec3(-50.0, 0.0, -50.0));
        casters.extend(glm::dvec3(50.0, 1.0, 50.0));
        const glm::dvec3 direction(0.0, -1.0, 0.0);
        const glm::dmat4 projection = glm::perspective(0.8, 1.0, 0.1, 100.0);
        auto fitFrom = [&](double x) {
            const glm::dmat4 world = glm::inverse(glm::lookAt(
                glm::dvec3(x, 5.0, 5.0), glm::dvec3(x, 0.0, 0.0), glm::dvec3(0.0, 1.0, 0.0)));
            const auto corners = viewFrustumCorners(world, projection, 0.1, 12.0);
            return fitDirectionalShadow(direction, casters, corners, 1024);
        };
        const ShadowProjection a = fitFrom(0.0), b = fitFrom(0.013);
        CHECK(2.0 / a.projection[0][0] < 64.0); // far smaller than the 100-unit casters
        // A small camera move shifts the window by whole texels only (no shimmering).
        CHECK(a.texelWorldSize == b.texelWorldSize);
        const double shift = (a.projection[3][0] - b.projection[3][0]) / a.projection[0][0];
        CHECK(std::abs(shift / a.texelWorldSize - std::round(shift / a.texelWorldSize)) < 1e-6);
    }

    TEST_CASE("spot shadow frustum covers the outer cone") {
        const glm::dvec3 position(1.0, 4.0, 0.0), direction(0.0, -1.0, 0.0);
        const double outer = 0.6;
        const ShadowProjection p = fitSpotShadow(position, direction, outer, 0.1, 10.0, 512);
        // A point on the cone's edge, 5 units down, projects inside the map.
        const glm::dvec3 edge = position + 5.0 * glm::dvec3(std::sin(outer), -std::cos(outer), 0.0);
        const glm::dvec3 n = toNdc(p.viewProjection(), edge);
        CHECK(insideNdc(n));
        CHECK(std::abs(n.x) > 0.95); // and close to its border: the frustum is not oversized
    }

    TEST_CASE("cube shadow faces follow GL's face order and orientation") {
        const glm::dvec3 light(1.0, 2.0, 3.0);
        const auto faces = cubeShadowFaces(light, 0.1, 20.0, 256);
        const glm::dvec3 axes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                    {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
        for (size_t i = 0; i < 6; ++i) {
            CAPTURE(i);
            const glm::dvec3 n = toNdc(faces[i].viewProjection(), light + axes[i] * 5.0);
            CHECK(std::abs(n.x) < 1e-9);
            CHECK(std::abs(n.y) < 1e-9);
            CHECK(insideNdc(n));
        }
        // GL's +X face: s grows towards -Z and t towards -Y (the cube-map addressing table).
        const glm::dvec3 n = toNdc(faces[0].viewProjection(), light + glm::dvec3(5.0, -1.0, -1.0));
        CHECK(n.x > 0.0);
        CHECK(n.y > 0.0); // rows are stored bottom-up, so t grows with NDC y
    }

} // TEST_SUITE
