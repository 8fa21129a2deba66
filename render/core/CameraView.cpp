#include "render/core/CameraView.h"

#include "scenegraph/VertexBounds.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {

CameraView CameraView::fromNode(const Scene& scene, NodeId cameraNode) {
    CameraView view;
    view.world = scene.worldMatrix(cameraNode);
    view.previousWorld = scene.previousWorldMatrix(cameraNode);
    const Node& node = scene.node(cameraNode);
    if (node.camera.valid() && node.camera.index() < scene.cameras.size()) {
        view.camera = scene.cameras[node.camera.index()];
        view.previousCamera = scene.previousCamera(node.camera);
    }
    return view;
}

CameraView CameraView::framing(const Scene& scene, double aspect, glm::dvec3 direction) {
    CameraView view;
    // The vertices' own box, not worldBounds()' transformed boxes: those grow with a node's
    // rotation, so the same model framed differently once a publishing tool had joined its
    // meshes under one rotated node (glTF Transform's optimize, OrientationTest).
    Aabb bounds = exactWorldBounds(scene);
    if (bounds.empty())
        bounds.extend(glm::dvec3(-1.0)), bounds.extend(glm::dvec3(1.0));
    const glm::dvec3 center = bounds.center();
    const double radius = std::max(glm::length(bounds.size()) * 0.5, 1e-6);
    view.camera.yfov = 0.8;
    const double halfY = view.camera.yfov * 0.5;
    const double halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-6));
    const double distance = radius / std::sin(std::min(halfX, halfY)) * 1.05;
    const glm::dvec3 eye = center + glm::normalize(direction) * distance;
    // Looking straight down or up: +Y cannot be the up vector (lookAt's cross product is zero).
    const glm::dvec3 forward = glm::normalize(direction);
    const glm::dvec3 up =
        std::abs(forward.y) > 0.999 ? glm::dvec3(0.0, 0.0, -1.0) : glm::dvec3(0.0, 1.0, 0.0);
    view.world = glm::inverse(glm::lookAt(eye, center, up));
    view.camera.znear = std::max(distance - radius * 1.5, distance * 1e-3);
    view.camera.zfar = distance + radius * 1.5;
    view.clearHistory();
    return view;
}

ClipPlanes clipPlanesAround(const Aabb& bounds, glm::dvec3 eye) {
    if (bounds.empty())
        return {};
    const double radius = std::max(glm::length(bounds.size()) * 0.5, 1e-6);
    const double distance = glm::length(eye - bounds.center());
    return {.znear = std::max(distance - radius * 1.5, std::max(distance, radius) * 1e-3),
            .zfar = distance + radius * 1.5};
}

CameraView pathView(const CameraPath& path, const Scene& scene, double time, double previousTime) {
    CameraView view;
    const CameraPose now = path.sample(time);
    view.world = now.worldMatrix();
    view.previousWorld = path.sample(previousTime).worldMatrix();
    view.camera.type = Camera::Type::Perspective;
    view.camera.yfov = now.yfov;
    const CameraPathOptions& options = path.options();
    ClipPlanes planes;
    if (!options.znear || !options.zfar)
        planes = clipPlanesAround(scene.worldBounds(), now.position);
    // One plane given: the other from the bounds, kept on its side of it.
    view.camera.znear = options.znear.value_or(
        options.zfar && planes.znear >= *options.zfar ? *options.zfar * 1e-3 : planes.znear);
    view.camera.zfar = options.zfar.value_or(
        options.znear && planes.zfar <= *options.znear ? *options.znear * 2.0 : planes.zfar);
    return view;
}

FrameContext makeFrame(const Scene& scene, const CameraView& camera, int width, int height,
                       bool reversedZ) {
    FrameContext frame;
    frame.width = width;
    frame.height = height;
    frame.cameraPosition = camera.position();
    frame.view = camera.view();
    frame.previousView = camera.previousView();
    frame.reversedZ = reversedZ;
    // The image's own aspect wins over the file's aspectRatio, so nothing is stretched.
    const double aspect = double(width) / double(height);
    auto projectionOf = [&](Camera projection) {
        projection.aspectRatio = 0.0;
        return reversedZ ? projection.reversedZProjection(aspect) : projection.projection(aspect);
    };
    frame.projection = projectionOf(camera.camera);
    frame.previousProjection = projectionOf(camera.previousCamera.value_or(camera.camera));
    frame.nearPlane = camera.camera.znear;
    // The visible slice ends at the scene's far side (infinite projections included).
    double far = camera.camera.zfar;
    const Aabb bounds = scene.worldBounds();
    if (!bounds.empty()) {
        const double sceneFar =
            glm::length(bounds.center() - frame.cameraPosition) + glm::length(bounds.size()) * 0.5;
        far = std::min(far, std::max(sceneFar, frame.nearPlane * 2.0));
    }
    if (!std::isfinite(far))
        far = frame.nearPlane * 1000.0;
    frame.farPlane = far;
    return frame;
}

} // namespace penumbra
