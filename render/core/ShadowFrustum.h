#pragma once
// The light-space projections of the shadow pass, in world coordinates and double precision.
// Pure math (no GL), so the fitting and snapping rules are tested on the CPU.

#include "scenegraph/Bounds.h"

#include <glm/glm.hpp>

#include <array>
#include <span>

namespace penumbra {

struct ShadowProjection {
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    // World size of one shadow-map texel: the constant for orthographic maps, per unit of
    // distance from the light for perspective ones (spot, cube faces).
    double texelWorldSize = 0.0;
    double nearPlane = 0.0, farPlane = 0.0;

    glm::dmat4 viewProjection() const { return projection * view; }
};

// Directional light shining along `direction` (unit, the way the light travels). The frustum's
// x/y cover the intersection of the casters' bounds and the camera's view (`viewCorners`, the
// eight world-space corners of the visible frustum slice), its depth covers the casters. The
// light view has no translation and the square extent is rounded up to a power of two, with its
// origin snapped to whole texels: the map's texel grid stays fixed in the world as the camera
// moves, so shadow edges do not shimmer.
ShadowProjection fitDirectionalShadow(const glm::dvec3& direction, const Aabb& casterBounds,
                                      std::span<const glm::dvec3> viewCorners, int mapSize);

// The view of a directional light shining along unit `direction`: a rotation only, so a texel
// grid snapped in it is anchored at the world origin (fitDirectionalShadow, the cascades).
glm::dmat4 directionalLightView(const glm::dvec3& direction);

// Spot light at `position` shining along `direction`: a square perspective frustum whose half
// angle is the outer cone (plus a texel's margin), from nearPlane to farPlane.
ShadowProjection fitSpotShadow(const glm::dvec3& position, const glm::dvec3& direction,
                               double outerConeAngle, double nearPlane, double farPlane,
                               int mapSize);

// The six 90-degree faces of a point light's cube map in GL's face order (+X, -X, +Y, -Y, +Z,
// -Z), with the up vectors GL's cube-map addressing expects.
std::array<ShadowProjection, 6> cubeShadowFaces(const glm::dvec3& position, double nearPlane,
                                                double farPlane, int mapSize);

// Near and far distances from `position` that enclose `bounds` (a small fraction of far when
// the position is inside), for perspective shadow frusta.
glm::dvec2 depthRangeAround(const glm::dvec3& position, const Aabb& bounds);

// The eight corners of the view frustum slice [nearDistance, farDistance] of a perspective
// (or orthographic) camera, in world space.
std::array<glm::dvec3, 8> viewFrustumCorners(const glm::dmat4& cameraWorld,
                                             const glm::dmat4& projection, double nearDistance,
                                             double farDistance);

} // namespace penumbra
