#pragma once
// What a frame draws: one item per (mesh node, triangle primitive) of the active scene, with
// the node's world matrix now and one frame ago; nodes with a singular world matrix (a zero
// scale) are left out. Opaque and mask items come first; blended items follow, sorted back to
// front by their bounds' centre in view space. rebuild() reuses the list's storage, so a steady
// frame allocates nothing here.

#include "render/GpuScene.h"
#include "render/core/FrameContext.h"

#include <vector>

namespace penumbra {

struct DrawItem {
    NodeId node;
    const GpuPrimitive* primitive = nullptr;
    glm::dmat4 world{1.0};
    glm::dmat4 previousWorld{1.0};
    double viewDepth = 0.0; // distance along the view axis of the bounds' centre
    bool blended = false;
};

struct DrawList {
    std::vector<DrawItem> items;
    size_t firstBlended = 0;   // items[firstBlended..] are blended, back to front
    Aabb casterBounds;         // world bounds of everything drawn (all items cast shadows)
    bool anyNodeMoved = false; // some item's world matrix differs from the previous frame's

    void rebuild(GpuScene& gpuScene, const FrameContext& frame);

private:
    std::vector<DrawItem> mBlended; // scratch, kept for its capacity
};

} // namespace penumbra
