#pragma once
// A node's local transform: translation, rotation, scale (glTF's TRS), composed as T * R * S.

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace penumbra {

struct Transform {
    glm::dvec3 translation{0.0};
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0}; // w, x, y, z
    glm::dvec3 scale{1.0};

    glm::dmat4 toMatrix() const;
};

} // namespace penumbra
