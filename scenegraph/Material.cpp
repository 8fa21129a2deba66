#include "Material.h"

#include <cmath>

namespace penumbra {

glm::mat3 TextureTransform::matrix() const {
    // KHR_texture_transform's own GLSL: translation * rotation * scale, column-major.
    const float c = std::cos(rotation);
    const float s = std::sin(rotation);
    const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 r(c, s, 0, -s, c, 0, 0, 0, 1);
    const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return t * r * sc;
}

} // namespace penumbra
