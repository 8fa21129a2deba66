#include "render/core/ViewFrustum.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

ViewFrustum::ViewFrustum(const FrameContext& frame) : mCameraPosition(frame.cameraPosition) {
    const glm::dmat4 m = frame.viewProjection() * frame.fromCameraRelative();
    auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::dvec4 x = row(0), y = row(1), z = row(2), w = row(3);
    // GL clips to -w <= x, y <= w and to -w <= z <= w, or 0 <= z <= w with a 0..1 clip depth
    // (reversed-Z, glClipControl).
    mPlanes = {w + x, w - x, w + y, w - y, frame.reversedZ ? z : w + z, w - z};
}

bool ViewFrustum::outside(const Aabb& worldBounds) const {
    if (worldBounds.empty())
        return false; // no usable bounds (min > max in the file): draw it, as without culling
    glm::dvec3 low = worldBounds.min - mCameraPosition;
    glm::dvec3 high = worldBounds.max - mCameraPosition;
    const glm::dvec3 reach = glm::max(glm::abs(low), glm::abs(high));
    const double margin = 1e-5 * std::max({reach.x, reach.y, reach.z}) + 1e-9;
    low -= margin;
    high += margin;
    if (!std::isfinite(low.x + low.y + low.z + high.x + high.y + high.z))
        return false; // cannot decide: draw it
    for (const glm::dvec4& plane : mPlanes) {
        // The box corner furthest along the plane's normal.
        const glm::dvec3 corner(plane.x >= 0.0 ? high.x : low.x, plane.y >= 0.0 ? high.y : low.y,
                                plane.z >= 0.0 ? high.z : low.z);
        if (glm::dot(glm::dvec3(plane), corner) + plane.w < 0.0)
            return true;
    }
    return false;
}

} // namespace penumbra
