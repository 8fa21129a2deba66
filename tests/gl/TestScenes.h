#pragma once
// Small scenes built in code for the GL tests: analytic shapes whose expected images can be
// computed on the CPU.

#include "scenegraph/Scene.h"

#include <glm/glm.hpp>

namespace penumbra::test {

Primitive makeSphere(double radius, int slices, int stacks);
// Axis-aligned box centred at the origin, outward normals, 24 vertices.
Primitive makeBox(glm::vec3 halfSize);
// Square in the XZ plane facing +Y (CCW seen from above), side 2 * half.
Primitive makePlane(float half);
// Square in the XY plane at depth z facing +Z, side 2 * half, texcoords (0,0) at the top left.
Primitive makeQuad(float half, float z);
// The six walls of a room seen from inside (normals pointing in).
Primitive makeRoom(float half);

// Builds a scene node by node; finish() links roots and runs Scene::finalize().
class SceneBuilder {
public:
    MaterialId addMaterial(const Material& material);
    NodeId addMesh(const Primitive& primitive, MaterialId material, const glm::dvec3& position,
                   const glm::dvec3& scale = glm::dvec3(1.0));
    NodeId addLight(const Light& light, const glm::dmat4& world);
    NodeId addCamera(const Camera& camera, const glm::dvec3& eye, const glm::dvec3& target,
                     const glm::dvec3& up = glm::dvec3(0.0, 1.0, 0.0));
    Scene finish();

    Scene scene;
};

// A world matrix whose -Z axis (a light's shining direction) points along `direction`.
glm::dmat4 aimAlong(const glm::dvec3& position, const glm::dvec3& direction);

// Diffuse-only material (no specular), roughness 1, given base colour.
Material matteMaterial(const glm::vec3& color);

} // namespace penumbra::test
