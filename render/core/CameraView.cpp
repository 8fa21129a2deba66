#include "render/core/CameraView.h"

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
    Aabb bounds = scene.worldBounds();
    if (bounds.empty())
        bounds.extend(glm::dvec3(-1.0)), bounds.extend(glm::dvec3(1.0));
    const glm::dvec3 center = bounds.center();
    const double radius = std::max(glm::length(bounds.size()) * 0.5, 1e-6);
    view.camera.yfov = 0.8;
    const double halfY = view.camera.yfov * 0.5;
    const double halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-6));
    const double distance = radius / std::sin(std::min(halfX, halfY)) * 1.05;
    const glm::dvec3 eye = center + glm::normalize(direction) * distance;
    view.world = glm::inverse(glm::lookAt(eye, center, glm::dvec3(0.0, 1.0, 0.0)));
    view.camera.znear = std::max(distance - radius * 1.5, distance * 1e-3);
    view.camera.zfar = distance + radius * 1.5;
    view.clearHistory();
    return view;
}

} // namespace penumbra
