#include "Transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace penumbra {

glm::dmat4 Transform::toMatrix() const {
    // T * R * S written out column by column: cheaper and exacter than three matrix products.
    const glm::dmat3 r = glm::mat3_cast(rotation);
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(r[0] * scale.x, 0.0);
    m[1] = glm::dvec4(r[1] * scale.y, 0.0);
    m[2] = glm::dvec4(r[2] * scale.z, 0.0);
    m[3] = glm::dvec4(translation, 1.0);
    return m;
}

} // namespace penumbra
