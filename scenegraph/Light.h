#pragma once
// KHR_lights_punctual lights. A light shines down its node's local -Z axis.

#include <glm/glm.hpp>

#include <string>

namespace penumbra {

enum class LightType { Directional, Point, Spot };

struct Light {
    std::string name;
    LightType type = LightType::Point;
    glm::vec3 color{1.0f};
    float intensity = 1.0f; // candela (point, spot) or lux (directional)
    float range = 0.0f;     // 0: infinite (the extension's "undefined")
    float innerConeAngle = 0.0f;
    float outerConeAngle = 0.7853981633974483f; // pi / 4, the extension's default
    bool castsShadows = true;
};

} // namespace penumbra
