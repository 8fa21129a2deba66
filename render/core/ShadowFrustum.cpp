#include "render/core/ShadowFrustum.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {

namespace {

glm::dvec3 anyPerpendicularUp(const glm::dvec3& direction) {
    return std::abs(direction.y) > 0.99 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, 1.0, 0.0);
}

Aabb lightSpaceBounds(const glm::dmat4& view, std::span<const glm::dvec3> points) {
    Aabb box;
    for (const auto& p : points)
        box.extend(glm::dvec3(view * glm::dvec4(p, 1.0)));
    return box;
}

std::array<glm::dvec3, 8> corners(const Aabb& box) {
    std::array<glm::dvec3, 8> result;
    for (int i = 0; i < 8; ++i) {
        result[size_t(i)] = glm::dvec3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                       i & 4 ? box.max.z : box.min.z);
    }
    return result;
}

} // namespace

ShadowProjection fitDirectionalShadow(const glm::dvec3& direction, const Aabb& casterBounds,
                                      std::span<const glm::dvec3> viewCorners, int mapSize) {
    ShadowProjection result;
    const glm::dvec3 d = glm::normalize(direction);
    result.view = directionalLightView(d);
    if (casterBounds.empty())
        return result;

    const auto casterCorners = corners(casterBounds);
    const Aabb casters = lightSpaceBounds(result.view, casterCorners);
    Aabb region = casters;
    if (!viewCorners.empty()) {
        const Aabb visible = lightSpaceBounds(result.view, viewCorners);
        region.min.x = std::max(region.min.x, visible.min.x);
        region.min.y = std::max(region.min.y, visible.min.y);
        region.max.x = std::min(region.max.x, visible.max.x);
        region.max.y = std::min(region.max.y, visible.max.y);
        if (region.min.x >= region.max.x || region.min.y >= region.max.y)
            region = casters; // the view sees no caster: keep a valid (unused) frustum
    }

    // A power-of-two extent keeps the texel size constant while the view moves a little.
    const double extent =
        std::max({region.max.x - region.min.x, region.max.y - region.min.y, 1e-6});
    const double size = std::exp2(std::ceil(std::log2(extent)));
    const double texel = size / mapSize;
    const glm::dvec2 centre = (glm::dvec2(region.min) + glm::dvec2(region.max)) * 0.5;
    const glm::dvec2 origin = glm::floor((centre - size * 0.5) / texel) * texel;
    // Depth covers the casters only: receivers beyond them clamp to the far plane (lit unless a
    // caster is in front), receivers in front of them are lit anyway.
    const double margin = std::max(casters.size().z * 0.01, 1e-4);
    const double nearPlane = -casters.max.z - margin; // view space looks down -Z
    const double farPlane = -casters.min.z + margin;
    result.projection =
        glm::ortho(origin.x, origin.x + size, origin.y, origin.y + size, nearPlane, farPlane);
    result.texelWorldSize = texel;
    result.nearPlane = nearPlane;
    result.farPlane = farPlane;
    return result;
}

glm::dmat4 directionalLightView(const glm::dvec3& direction) {
    return glm::lookAt(glm::dvec3(0.0), direction, anyPerpendicularUp(direction));
}

ShadowProjection fitSpotShadow(const glm::dvec3& position, const glm::dvec3& direction,
                               double outerConeAngle, double nearPlane, double farPlane,
                               int mapSize) {
    ShadowProjection result;
    const glm::dvec3 d = glm::normalize(direction);
    result.view = glm::lookAt(position, position + d, anyPerpendicularUp(d));
    // One texel of margin so the cone's edge is never filtered against the border.
    // A cone of (nearly) zero angle still gets a frustum: tan(0) would make it singular.
    const double half =
        std::clamp(outerConeAngle * (1.0 + 2.0 / mapSize), 1e-4, glm::radians(85.0));
    result.projection = glm::perspective(2.0 * half, 1.0, nearPlane, farPlane);
    result.texelWorldSize = 2.0 * std::tan(half) / mapSize;
    result.nearPlane = nearPlane;
    result.farPlane = farPlane;
    return result;
}

std::array<ShadowProjection, 6> cubeShadowFaces(const glm::dvec3& position, double nearPlane,
                                                double farPlane, int mapSize) {
    static const glm::dvec3 kTargets[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                           {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    static const glm::dvec3 kUps[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                       {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    std::array<ShadowProjection, 6> faces;
    for (size_t i = 0; i < 6; ++i) {
        faces[i].view = glm::lookAt(position, position + kTargets[i], kUps[i]);
        faces[i].projection = glm::perspective(glm::radians(90.0), 1.0, nearPlane, farPlane);
        faces[i].texelWorldSize = 2.0 / mapSize;
        faces[i].nearPlane = nearPlane;
        faces[i].farPlane = farPlane;
    }
    return faces;
}

glm::dvec2 depthRangeAround(const glm::dvec3& position, const Aabb& bounds) {
    if (bounds.empty())
        return {0.05, 100.0};
    double farthest = 0.0;
    for (const auto& c : corners(bounds))
        farthest = std::max(farthest, glm::length(c - position));
    const glm::dvec3 nearest = glm::clamp(position, bounds.min, bounds.max);
    double nearDistance = glm::length(nearest - position) * 0.9;
    const double farDistance = farthest * 1.01 + 1e-3;
    // 1/1000 of the far distance keeps 24 bits of depth meaningful across the range.
    nearDistance = std::max(nearDistance, farDistance * 1e-3);
    return {nearDistance, farDistance};
}

std::array<glm::dvec3, 8> viewFrustumCorners(const glm::dmat4& cameraWorld,
                                             const glm::dmat4& projection, double nearDistance,
                                             double farDistance) {
    std::array<glm::dvec3, 8> result;
    const glm::dmat4 inverseProjection = glm::inverse(projection);
    // The slice's planes in NDC depth: project a view-space point at each distance.
    auto ndcDepth = [&](double distance) {
        glm::dvec4 clip = projection * glm::dvec4(0.0, 0.0, -distance, 1.0);
        return clip.z / clip.w;
    };
    const double zs[2] = {ndcDepth(nearDistance), ndcDepth(farDistance)};
    size_t k = 0;
    for (double z : zs) {
        for (int i = 0; i < 4; ++i) {
            glm::dvec4 ndc(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, std::clamp(z, -1.0, 1.0), 1.0);
            glm::dvec4 viewPoint = inverseProjection * ndc;
            viewPoint /= viewPoint.w;
            result[k++] = glm::dvec3(cameraWorld * viewPoint);
        }
    }
    return result;
}

} // namespace penumbra
