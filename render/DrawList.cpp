#include "render/DrawList.h"

#include "scenegraph/PosedBounds.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

void DrawList::add(DrawItem& item, const Aabb& worldBounds, const FrameContext& frame,
                   const ViewFrustum* frustum) {
    if (item.primitive->castsShadow())
        casterBounds.extend(worldBounds);
    item.worldBounds = worldBounds;
    item.inView = !frustum || !frustum->outside(worldBounds);
    outOfView += item.inView ? 0 : 1;
    const glm::dvec4 centre = frame.view * glm::dvec4(worldBounds.center(), 1.0);
    item.viewDepth = -centre.z;
    (item.blended ? mBlended : items).push_back(item);
}

void DrawList::rebuild(GpuScene& gpuScene, const FrameContext& frame, bool cullToView) {
    const Scene& scene = gpuScene.scene();
    items.clear();
    mBlended.clear();
    casterBounds = Aabb{};
    anyNodeMoved = false;
    anyDeformed = false;
    outOfView = 0;
    const ViewFrustum frustum(frame);
    const ViewFrustum* cull = cullToView ? &frustum : nullptr;
    for (NodeId id : scene.activeNodes()) {
        const Node& node = scene.node(id);
        if (!node.mesh.valid() || node.mesh.index() >= scene.meshes.size())
            continue;
        if (drawnDeformed(scene, id)) {
            addDeformed(gpuScene, frame, cull, id);
            continue;
        }
        const glm::dmat4& world = scene.worldMatrix(id);
        // A zero scale (or a non-finite matrix) flattens the node to nothing: it has no area to
        // draw and no normal matrix (the inverse does not exist).
        const double determinant = glm::determinant(glm::dmat3(world));
        if (determinant == 0.0 || !std::isfinite(determinant))
            continue;
        const glm::dmat4& previousWorld = scene.previousWorldMatrix(id);
        for (const GpuPrimitive& primitive : gpuScene.mesh(node.mesh).primitives) {
            DrawItem item;
            item.node = id;
            item.primitive = &primitive;
            item.world = world;
            item.previousWorld = previousWorld;
            item.localBounds = primitive.bounds;
            anyNodeMoved = anyNodeMoved || world != previousWorld;
            item.blended = gpuScene.material(primitive.material).drawnBlended();
            add(item, primitive.bounds.transformed(world), frame, cull);
        }
    }
    firstBlended = items.size();
    // std::sort (std::stable_sort may allocate a buffer); equal depths keep scene order through
    // the node id, so the order is the same every frame.
    std::sort(mBlended.begin(), mBlended.end(), [](const DrawItem& a, const DrawItem& b) {
        if (a.viewDepth != b.viewDepth)
            return a.viewDepth > b.viewDepth;
        if (a.node.index() != b.node.index())
            return a.node.index() < b.node.index();
        return a.primitive < b.primitive;
    });
    items.insert(items.end(), mBlended.begin(), mBlended.end());
}

void DrawList::addDeformed(GpuScene& gpuScene, const FrameContext& frame,
                           const ViewFrustum* frustum, NodeId id) {
    const Scene& scene = gpuScene.scene();
    const Node& node = scene.node(id);
    anyDeformed = true;
    const bool skinned = node.skin.valid() && node.skin.index() < scene.skins.size() &&
                         !scene.skins[node.skin.index()].joints.empty();
    const bool weightsMoved = node.weights != scene.previousWeights(id);
    // Skinned: placed by the first joint (the anchor), moving when any joint moves.
    glm::dmat4 anchor(1.0);
    bool jointsMoved = false;
    if (skinned) {
        const Skin& skin = scene.skins[node.skin.index()];
        anchor = glm::translate(glm::dmat4(1.0), glm::dvec3(scene.worldMatrix(skin.joints[0])[3]));
        for (NodeId joint : skin.joints)
            jointsMoved =
                jointsMoved || scene.worldMatrix(joint) != scene.previousWorldMatrix(joint);
    }
    const glm::dmat4 toAnchor = glm::inverse(anchor);
    for (const GpuPrimitive& primitive : gpuScene.mesh(node.mesh).primitives) {
        const Primitive& source = *primitive.source;
        DrawItem item;
        item.node = id;
        item.primitive = &primitive;
        item.morphed = source.morphed();
        if (skinned && source.skinned()) {
            item.skin = node.skin;
            item.world = item.previousWorld = anchor;
            item.localBounds =
                skinnedBounds(source, scene.skins[node.skin.index()], scene.worldMatrices(),
                              toAnchor, morphGrowth(source, node.weights));
            anyNodeMoved = anyNodeMoved || jointsMoved;
        } else {
            item.world = scene.worldMatrix(id);
            item.previousWorld = scene.previousWorldMatrix(id);
            const double determinant = glm::determinant(glm::dmat3(item.world));
            if (determinant == 0.0 || !std::isfinite(determinant))
                continue;
            item.instanceCount = uint32_t(node.instances.size());
            item.mirroredInstances = gpuScene.mirroredInstances(id);
            item.localBounds = rigidPrimitiveBounds(source, node);
            anyNodeMoved = anyNodeMoved || item.world != item.previousWorld;
        }
        anyNodeMoved = anyNodeMoved || (item.morphed && weightsMoved);
        item.blended = gpuScene.material(primitive.material).drawnBlended();
        add(item, item.localBounds.transformed(item.world), frame, frustum);
    }
}

} // namespace penumbra
