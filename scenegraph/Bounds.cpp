#include "Bounds.h"

#include <cmath>

namespace penumbra {

Aabb Aabb::transformed(const glm::dmat4& m) const {
    if (empty())
        return {};
    // Arvo's method: each output axis is the translation plus, per input axis, the smaller or
    // larger of the two products (the same box as transforming all eight corners).
    Aabb out;
    for (int row = 0; row < 3; ++row) {
        double lo = m[3][row];
        double hi = m[3][row];
        for (int col = 0; col < 3; ++col) {
            const double a = m[col][row] * min[col];
            const double b = m[col][row] * max[col];
            lo += std::min(a, b);
            hi += std::max(a, b);
        }
        out.min[row] = lo;
        out.max[row] = hi;
    }
    return out;
}

} // namespace penumbra
