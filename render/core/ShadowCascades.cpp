#include "render/core/ShadowCascades.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace penumbra {

std::array<double, kMaxShadowCascades + 1> cascadeSplits(double nearDistance, double farDistance,
                                                         int count, double lambda) {
    std::array<double, kMaxShadowCascades + 1> splits;
    splits.fill(farDistance);
    count = std::clamp(count, 1, kMaxShadowCascades);
    splits[0] = nearDistance;
    // An orthographic camera may have its near plane at 0, where the logarithm has no start.
    const double logNear = std::max(nearDistance, farDistance * 1e-6);
    for (int i = 1; i < count; ++i) {
        const double t = double(i) / double(count);
        const double logarithmic = logNear * std::pow(farDistance / logNear, t);
        const double uniform = nearDistance + (farDistance - nearDistance) * t;
        splits[size_t(i)] = lambda * logarithmic + (1.0 - lambda) * uniform;
    }
    return splits;
}

BoundingSphere frustumSliceSphere(const glm::dmat4& cameraWorld, const glm::dmat4& projection,
                                  double nearDistance, double farDistance) {
    // The slice's corners in view space (the camera looks down -Z).
    const auto corners = viewFrustumCorners(glm::dmat4(1.0), projection, nearDistance, farDistance);
    double nearRadius = 0.0, farRadius = 0.0; // squared distances of the corners from the axis
    for (size_t i = 0; i < 8; ++i) {
        const double r = corners[i].x * corners[i].x + corners[i].y * corners[i].y;
        (i < 4 ? nearRadius : farRadius) = std::max(i < 4 ? nearRadius : farRadius, r);
    }
    // The depth c on the axis equally far from both rings: (c - n)^2 + rn^2 = (f - c)^2 + rf^2;
    // past the far plane (wide slices) the far ring alone decides.
    const double depthRange = farDistance - nearDistance;
    double centreDepth = nearDistance;
    if (depthRange > 0.0) {
        centreDepth =
            (farDistance * farDistance - nearDistance * nearDistance + farRadius - nearRadius) /
            (2.0 * depthRange);
        centreDepth = std::clamp(centreDepth, nearDistance, farDistance);
    }
    const glm::dvec3 centre(0.0, 0.0, -centreDepth);
    double radius = 0.0;
    for (const glm::dvec3& corner : corners)
        radius = std::max(radius, glm::length(corner - centre));
    return {glm::dvec3(cameraWorld * glm::dvec4(centre, 1.0)), radius};
}

CascadeTile cascadeTile(int cascade, int count) {
    CascadeTile tile;
    tile.columns = count > 1 ? 2 : 1;
    tile.rows = (count + 1) / 2;
    tile.column = cascade % 2;
    tile.row = cascade / 2;
    return tile;
}

ShadowCascades fitShadowCascades(const glm::dvec3& direction, const Aabb& casterBounds,
                                 const glm::dmat4& cameraWorld, const glm::dmat4& projection,
                                 double nearDistance, double farDistance, int count, double lambda,
                                 int mapSize, int marginTexels) {
    ShadowCascades result;
    result.count = std::clamp(count, 1, kMaxShadowCascades);
    result.splits = cascadeSplits(nearDistance, farDistance, result.count, lambda);
    if (casterBounds.empty())
        return result;
    const glm::dmat4 view = directionalLightView(glm::normalize(direction));

    // Depth covers every caster (as fitDirectionalShadow): a caster outside a cascade's square
    // can still shadow a receiver inside it.
    Aabb casters;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner(i & 1 ? casterBounds.max.x : casterBounds.min.x,
                                i & 2 ? casterBounds.max.y : casterBounds.min.y,
                                i & 4 ? casterBounds.max.z : casterBounds.min.z);
        casters.extend(glm::dvec3(view * glm::dvec4(corner, 1.0)));
    }
    const double depthMargin = std::max(casters.size().z * 0.01, 1e-4);
    const double nearPlane = -casters.max.z - depthMargin; // view space looks down -Z
    const double farPlane = -casters.min.z + depthMargin;

    // One texel more than asked for: snapping moves the square by up to a texel.
    const int margin = std::clamp(marginTexels, 0, mapSize / 4) + 1;
    const double usableTexels = std::max(mapSize - 2 * margin, 1);
    for (int c = 0; c < result.count; ++c) {
        ShadowCascade& cascade = result.cascades[size_t(c)];
        cascade.nearDepth = result.splits[size_t(c)];
        cascade.farDepth = result.splits[size_t(c) + 1];
        cascade.slice =
            frustumSliceSphere(cameraWorld, projection, cascade.nearDepth, cascade.farDepth);
        const double radius = std::max(cascade.slice.radius, 1e-6);
        // The texel size follows from the radius alone, which does not change as the camera
        // moves or turns; the origin on whole texels keeps the grid fixed in the world.
        const double texel = 2.0 * radius / usableTexels;
        const double side = texel * mapSize;
        const glm::dvec2 centre(view * glm::dvec4(cascade.slice.centre, 1.0));
        cascade.origin = glm::floor((centre - side * 0.5) / texel) * texel;
        cascade.side = side;
        cascade.projection.view = view;
        cascade.projection.projection =
            glm::ortho(cascade.origin.x, cascade.origin.x + side, cascade.origin.y,
                       cascade.origin.y + side, nearPlane, farPlane);
        cascade.projection.texelWorldSize = texel;
        cascade.projection.nearPlane = nearPlane;
        cascade.projection.farPlane = farPlane;
    }
    return result;
}

CascadeLookup cascadeLookup(const ShadowCascades& cascades, double texelOffset,
                            const glm::dvec3& cameraForward) {
    CascadeLookup lookup;
    lookup.count = cascades.count;
    lookup.splits = glm::vec4(std::numeric_limits<float>::max());
    lookup.atlas.fill(glm::vec4(0.0f));
    for (int c = 0; c < cascades.count; ++c) {
        const ShadowCascade& cascade = cascades.cascades[size_t(c)];
        const CascadeTile tile = cascadeTile(c, cascades.count);
        const double side = std::max(cascade.side, 1e-12);
        // u = (column + (x - origin.x) / side) / columns, v likewise with rows.
        lookup.atlas[size_t(c)] = glm::vec4(1.0 / (side * tile.columns), 1.0 / (side * tile.rows),
                                            (tile.column - cascade.origin.x / side) / tile.columns,
                                            (tile.row - cascade.origin.y / side) / tile.rows);
        lookup.normalOffsets[c] = float(texelOffset * cascade.projection.texelWorldSize);
        if (c + 1 < cascades.count)
            lookup.splits[c] = float(cascade.farDepth);
    }
    // glm::ortho's depth: (-z - near) / (far - near), the same for every cascade.
    const ShadowProjection& first = cascades.cascades[0].projection;
    const double range = first.farPlane - first.nearPlane;
    if (range > 0.0)
        lookup.depth = glm::vec2(-1.0 / range, -first.nearPlane / range);
    lookup.viewForward = glm::vec3(glm::normalize(cameraForward));
    lookup.lightRotation = glm::mat3(glm::dmat3(first.view));
    return lookup;
}

} // namespace penumbra
