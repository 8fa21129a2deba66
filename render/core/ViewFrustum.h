#pragma once
// The main camera's clip volume as six planes, for view-frustum culling (DrawList). Pure math
// (no GL). Planes are taken from the frame's view-projection (Gribb and Hartmann) in
// camera-relative world space, so the test keeps its precision far from the origin; reversed-Z
// and infinite projections give the right (or a never-culling) near/far pair.

#include "render/core/FrameContext.h"

#include "scenegraph/Bounds.h"

#include <array>

namespace penumbra {

class ViewFrustum {
public:
    explicit ViewFrustum(const FrameContext& frame);

    // True when the world-space box lies wholly outside one of the planes: nothing in it can
    // reach a pixel (an empty or non-finite box is never culled). The box is first grown by a
    // margin far above float rounding (1e-5 of its distance and size), so a box the GPU might still
    // rasterise a pixel of is never culled.
    bool outside(const Aabb& worldBounds) const;

private:
    glm::dvec3 mCameraPosition;
    std::array<glm::dvec4, 6> mPlanes; // xyz . p + w >= 0 inside, p camera-relative
};

} // namespace penumbra
