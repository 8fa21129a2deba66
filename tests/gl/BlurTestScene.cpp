#include "BlurTestScene.h"

#include "TestScenes.h"

#include <glm/gtc/quaternion.hpp>

namespace penumbra::test {

BlurScene makeBlurScene() {
    BlurScene s;
    SceneBuilder builder;
    const MaterialId grey = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
    const MaterialId blue = builder.addMaterial(matteMaterial({0.05f, 0.1f, 0.4f}));
    s.box = builder.addMesh(makeBox(glm::vec3(0.5f)), grey, glm::dvec3(0.0));
    const NodeId wall = builder.addMesh(makePlane(6.0f), blue, glm::dvec3(0.0, 0.0, -2.0));
    Light light;
    light.type = LightType::Directional;
    light.intensity = 2.0f;
    builder.addLight(light, aimAlong(glm::dvec3(0.0), glm::dvec3(-0.3, -0.4, -1.0)));
    Camera camera;
    camera.yfov = 0.8;
    camera.znear = 0.5;
    camera.zfar = 30.0;
    s.camera = builder.addCamera(camera, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
    s.scene = builder.finish();
    // The plane faces +Y; stand it up to face the camera.
    Transform standing;
    standing.translation = glm::dvec3(0.0, 0.0, -2.0);
    standing.rotation = glm::angleAxis(glm::radians(90.0), glm::dvec3(1.0, 0.0, 0.0));
    s.scene.setTransform(wall, standing);
    return s;
}

BlurFrame renderBlurFrame(Renderer& renderer, const BlurScene& s, const RenderSettings& settings) {
    renderer.render(s.scene, CameraView::fromNode(s.scene, s.camera), settings);
    BlurFrame frame;
    frame.display = renderer.readDisplay();
    frame.hdr = renderer.readHdr();
    return frame;
}

} // namespace penumbra::test
