#include "Material.h"

#include <cmath>

namespace penumbra {

glm::mat3 TextureTransform::matrix() const {
    // translation * rotation * scale. The rotation, in rows, is [[cos, sin], [-sin, cos]]:
    // u' = cos u + sin v, v' = -sin u + cos v (three.js and the Khronos sample viewer agree;
    // the extension's GLSL sample, read as GLSL's column-major constructor, is the transpose,
    // which turns TextureTransformTest's arrows towards its red "wrong direction" markers).
    const float c = std::cos(rotation);
    const float s = std::sin(rotation);
    const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
    const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1); // glm: columns (c, -s), (s, c)
    const glm::mat3 sc(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
    return t * r * sc;
}

} // namespace penumbra
