#pragma once
// Per-frame camera values every pass reads: the current and previous view and projection, in
// double precision, and the camera-relative frame the GPU works in (world minus the camera's
// position, so float precision is spent near the viewer even in geo-scale scenes).

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace penumbra {

struct FrameContext {
    int width = 0, height = 0;
    glm::dvec3 cameraPosition{0.0};
    glm::dmat4 view{1.0}, previousView{1.0};
    // The main pass's projections, now and one frame ago (a zoom changes the previous one):
    // reversed-Z (clip depth 0..1, near -> 1) when reversedZ, else GL's -1..1.
    glm::dmat4 projection{1.0}, previousProjection{1.0};
    bool reversedZ = false;
    double nearPlane = 0.0, farPlane = 0.0; // the visible slice (far is finite)

    glm::dmat4 viewProjection() const { return projection * view; }
    glm::dmat4 previousViewProjection() const { return previousProjection * previousView; }
    // World -> camera-relative world.
    glm::dmat4 toCameraRelative() const { return glm::translate(glm::dmat4(1.0), -cameraPosition); }
    // Camera-relative world -> world.
    glm::dmat4 fromCameraRelative() const {
        return glm::translate(glm::dmat4(1.0), cameraPosition);
    }
};

} // namespace penumbra
