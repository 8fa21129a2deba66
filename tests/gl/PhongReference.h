#pragma once
// CPU reference for the main pass: exact ray/triangle hits (with the barycentric normal the
// rasteriser interpolates) and digest equations 2.0-2.4 evaluated in double precision, using
// PhongMapping's light and material state.

#include "scenegraph/PhongMapping.h"
#include "scenegraph/Scene.h"

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace penumbra::test {

struct SurfaceHit {
    glm::dvec3 position;
    glm::dvec3 normal; // unit, interpolated like the GPU's
};

// The nearest hit of the ray with any triangle of the mesh primitive placed by `world`.
std::optional<SurfaceHit> intersect(const Primitive& primitive, const glm::dmat4& world,
                                    const glm::dvec3& origin, const glm::dvec3& direction);

// The ray through the centre of pixel (x, y) (rows top to bottom) of a width x height image.
void pixelRay(const glm::dmat4& viewProjection, int width, int height, int x, int y,
              glm::dvec3& origin, glm::dvec3& direction);

// Linear colour: m_e + m_a a_scene + sum att spot (m_a l_a + m_d l_d max(N.L, 0) +
// [N.L > 0] m_s l_s max(R.V, 0)^s).
glm::dvec3 evaluatePhong(const PhongMaterial& material, const std::vector<PhongLight>& lights,
                         const glm::dvec3& sceneAmbient, const glm::dvec3& position,
                         const glm::dvec3& normal, const glm::dvec3& eye, SpotFalloff falloff);

// The display pass's clamp + sRGB encoding to 8 bits.
int encodeSrgb8(double linear);

} // namespace penumbra::test
