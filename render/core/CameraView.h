#pragma once
// The camera a frame is rendered from: its world matrix and projection parameters now and one
// frame ago (for velocity). Built from a camera node (history from the scene graph) or
// by framing the scene's bounds (a still camera: previous == current).

#include "render/core/FrameContext.h"
#include "scenegraph/Camera.h"
#include "scenegraph/CameraPath.h"
#include "scenegraph/Scene.h"

#include <glm/glm.hpp>

#include <optional>

namespace penumbra {

struct CameraView {
    glm::dmat4 world{1.0};         // camera to world, now
    glm::dmat4 previousWorld{1.0}; // camera to world, previous frame
    Camera camera;
    // The projection parameters one frame ago (a zoom changes them); empty: the same as camera.
    std::optional<Camera> previousCamera;

    static CameraView fromNode(const Scene& scene, NodeId cameraNode);
    // Looks at the centre of the scene's bounds from `direction` (towards the camera), far
    // enough that the bounding sphere fits the vertical and horizontal field of view. The
    // bounds are exactWorldBounds (every vertex as posed now), so the framing does not depend
    // on how the file splits the model into nodes; it costs a pass over the vertices.
    static CameraView framing(const Scene& scene, double aspect,
                              glm::dvec3 direction = glm::dvec3(0.6, 0.5, 1.0));

    glm::dvec3 position() const { return glm::dvec3(world[3]); }
    glm::dmat4 view() const { return glm::inverse(world); }
    glm::dmat4 previousView() const { return glm::inverse(previousWorld); }
    glm::dmat4 projection(double aspect) const { return camera.projection(aspect); }
    // A still camera: no history (a cut, or a view built by hand).
    void clearHistory() {
        previousWorld = world;
        previousCamera.reset();
    }
};

// Near and far planes that enclose `bounds` seen from `eye`, for any scene size: far = the distance
// to the bounds' centre + 1.5 radii, near = that distance - 1.5 radii but no closer than 1/1000 of
// the larger of the distance and the radius (the eye inside the bounds). The viewer camera's rule;
// a framing camera's planes are the same. Empty bounds: 0.1 and 1000.
struct ClipPlanes {
    double znear = 0.1;
    double zfar = 1000.0;
};
ClipPlanes clipPlanesAround(const Aabb& bounds, glm::dvec3 eye);

// A camera path's view at `time`, its previous frame the path at `previousTime` (equal: no
// motion). The path's znear and zfar where it sets them, else clipPlanesAround() the scene's
// bounds as they are now (Scene::worldBounds(), which contains every posed vertex), so the frame
// depends only on its time.
CameraView pathView(const CameraPath& path, const Scene& scene, double time, double previousTime);

// The frame's camera values as the renderer uses them: the image's aspect wins over the camera's
// aspectRatio, and the far plane ends at the scene's far side (finite even for an infinite
// projection). GL-free, so references and measurements see the frame the renderer draws.
FrameContext makeFrame(const Scene& scene, const CameraView& camera, int width, int height,
                       bool reversedZ);

} // namespace penumbra
