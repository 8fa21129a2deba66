#pragma once
// Axis-aligned bounding boxes in double precision (world coordinates may be geo-scale).

#include <glm/glm.hpp>

#include <limits>

namespace penumbra {

struct Aabb {
    glm::dvec3 min{std::numeric_limits<double>::infinity()};
    glm::dvec3 max{-std::numeric_limits<double>::infinity()};

    bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    glm::dvec3 center() const { return (min + max) * 0.5; }
    glm::dvec3 size() const { return empty() ? glm::dvec3(0.0) : max - min; }

    void extend(const glm::dvec3& p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void extend(const Aabb& other) {
        if (!other.empty()) {
            extend(other.min);
            extend(other.max);
        }
    }
    // The box around the eight transformed corners (exact for affine transforms of the box).
    Aabb transformed(const glm::dmat4& m) const;
};

} // namespace penumbra
