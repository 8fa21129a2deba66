#include "PeerScene.h"

#include "scenegraph/VertexBounds.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace penumbra::test {

PeerStage stageLikeThreeJs(Scene& scene, int width, int height,
                           const std::optional<Aabb>& framing) {
    // The harness frames the vertices in their rest pose (no animation plays there).
    scene.setPlayingAnimations({});
    scene.update(0.0);
    const Aabb bounds = framing ? *framing : exactWorldBounds(scene);
    if (bounds.empty())
        throw std::runtime_error("stageLikeThreeJs: the scene has empty bounds");
    const glm::dvec3 centre = bounds.center();
    const double radius = std::max(1e-6, 0.5 * glm::length(bounds.size()));
    const double aspect = double(width) / double(height);

    PeerStage stage;
    stage.framed = bounds;
    Camera& camera = stage.view.camera;
    camera.type = Camera::Type::Perspective;
    camera.yfov = 45.0 * std::numbers::pi / 180.0;
    const double halfY = camera.yfov / 2, halfX = std::atan(std::tan(halfY) * aspect);
    const double distance = 1.05 * radius / std::sin(std::min(halfX, halfY));
    camera.znear = std::max(radius * 0.01, distance - 4 * radius);
    camera.zfar = distance + 6 * radius;
    const glm::dvec3 eye = centre + distance * glm::normalize(glm::dvec3(0.55, 0.35, 1.0));
    stage.view.world = glm::inverse(glm::lookAt(eye, centre, glm::dvec3(0.0, 1.0, 0.0)));
    stage.view.clearHistory();

    Light sun;
    sun.name = "PeerSun";
    sun.type = LightType::Directional;
    sun.intensity = 2.5f;
    scene.lights.push_back(sun);
    const glm::dvec3 sunPosition = centre + 4 * radius * glm::normalize(glm::dvec3(-0.6, 1.2, 0.7));
    Node node;
    node.name = "PeerSun";
    node.light = LightId{scene.lights.size() - 1};
    node.matrix = glm::inverse(glm::lookAt(sunPosition, centre, glm::dvec3(0.0, 1.0, 0.0)));
    const NodeId id = scene.addNode(std::move(node));
    if (scene.sceneRoots.empty())
        throw std::runtime_error("stageLikeThreeJs: the scene has no scene roots");
    for (SceneRoots& roots : scene.sceneRoots)
        roots.roots.push_back(id);
    if (std::string error = scene.finalize(); !error.empty())
        throw std::runtime_error("stageLikeThreeJs: " + error);

    RenderSettings& s = stage.settings;
    s.width = width;
    s.height = height;
    s.motionBlur.enabled = false;
    s.defaultLight = false;
    s.ambient = glm::vec3(float(0.6 / std::numbers::pi));
    s.clearColor = glm::vec4(0.55f, 0.6f, 0.66f, 1.0f);
    return stage;
}

} // namespace penumbra::test
