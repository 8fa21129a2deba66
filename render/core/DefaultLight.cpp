#include "render/core/DefaultLight.h"

#include <glm/gtc/matrix_transform.hpp>

namespace penumbra {

PhongLight cameraLight(const CameraView& camera) {
    Light light;
    light.type = LightType::Directional;
    light.intensity = 3.0f;
    const glm::dvec3 d = glm::normalize(glm::dvec3(0.4, -0.6, -1.0));
    const glm::dmat4 aim = glm::inverse(glm::lookAt(glm::dvec3(0.0), d, glm::dvec3(0, 1, 0)));
    glm::dmat4 cameraRotation = camera.world;
    cameraRotation[3] = glm::dvec4(0.0, 0.0, 0.0, 1.0);
    return toPhongLight(light, cameraRotation * aim);
}

std::optional<PhongLight> defaultLight(size_t sceneLights, const RenderSettings& settings,
                                       const CameraView& camera) {
    if (sceneLights > 0 || !settings.defaultLight)
        return std::nullopt;
    return cameraLight(camera);
}

} // namespace penumbra
