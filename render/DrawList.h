#pragma once
// What a frame draws: one item per (mesh node, primitive) of the active scene, with
// the node's world matrix now and one frame ago; nodes with a singular world matrix (a zero
// scale) are left out. Opaque and mask items come first; blended items follow, sorted back to
// front by their bounds' centre in view space. rebuild() reuses the list's storage, so a steady
// frame allocates nothing here.
//
// View-frustum culling (rebuild's cullToView): an item whose world bounds lie outside the camera's
// clip volume is kept in the list (the shadow pass may still need it as a caster) but marked
// !inView, and the main pass skips it. It cannot reach a pixel this frame, whatever it did last
// frame (velocities are written only where the item is drawn now), so the image is the same.
//
// Deformed items (render/DeformationBuffers.h): a skinned primitive's world matrix is a
// translation to its anchor, the first joint's position, because its joint matrices are
// relative to that point (the mesh node's own transform is unused, as glTF says); its bounds are
// the posed joint bounds (scenegraph/PosedBounds.h). Morphed and instanced items keep their node's
// matrices; their bounds grow by the weighted displacements and cover every instance.

#include "render/GpuScene.h"
#include "render/core/FrameContext.h"
#include "render/core/ViewFrustum.h"

#include <vector>

namespace penumbra {

struct DrawItem {
    NodeId node;
    const GpuPrimitive* primitive = nullptr;
    glm::dmat4 world{1.0};
    glm::dmat4 previousWorld{1.0};
    double viewDepth = 0.0; // distance along the view axis of the bounds' centre
    bool blended = false;
    bool inView = true; // false: outside the view frustum (a shadow caster only)
    Aabb localBounds;   // bounds in the space `world` maps to world (the primitive's, if rigid)
    Aabb worldBounds;   // localBounds in world space (the point shadows' range test)
    // Deformation; all zero for a rigid item. DeformationBuffers::update() fills the offsets.
    SkinId skin;                            // valid: skinned by this skin
    bool morphed = false;                   // morph targets with the node's weights
    uint32_t instanceCount = 0;             // > 0: EXT_mesh_gpu_instancing
    uint32_t mirroredInstances = 0;         // of those, the last ones mirror (GpuScene)
    uint32_t jointBase = 0, jointCount = 0; // into the frame's joint matrices
    uint32_t morphBase = 0, morphCount = 0; // into the frame's active morph weights
    uint64_t deformation = 0;               // changes whenever the frame's poses change
    bool deformed() const { return skin.valid() || morphed || instanceCount > 0; }
};

struct DrawList {
    std::vector<DrawItem> items;
    size_t firstBlended = 0; // items[firstBlended..] are blended, back to front
    // World bounds of the items that cast shadows: every triangle primitive (points and lines
    // cast none, GpuPrimitive::castsShadow()).
    Aabb casterBounds;
    bool anyNodeMoved = false; // some item's world matrix (or pose) differs from last frame's
    bool anyDeformed = false;  // some item is skinned, morphed or instanced
    size_t outOfView = 0;      // items marked !inView

    void rebuild(GpuScene& gpuScene, const FrameContext& frame, bool cullToView = false);

private:
    void addDeformed(GpuScene& gpuScene, const FrameContext& frame, const ViewFrustum* frustum,
                     NodeId id);
    void add(DrawItem& item, const Aabb& worldBounds, const FrameContext& frame,
             const ViewFrustum* frustum);

    std::vector<DrawItem> mBlended; // scratch, kept for its capacity
};

} // namespace penumbra
