#include "render/DrawList.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

void DrawList::rebuild(GpuScene& gpuScene, const FrameContext& frame) {
    const Scene& scene = gpuScene.scene();
    items.clear();
    mBlended.clear();
    casterBounds = Aabb{};
    anyNodeMoved = false;
    for (NodeId id : scene.activeNodes()) {
        const Node& node = scene.node(id);
        if (!node.mesh.valid() || node.mesh.index() >= scene.meshes.size())
            continue;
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
            anyNodeMoved = anyNodeMoved || world != previousWorld;
            const Aabb bounds = primitive.bounds.transformed(world);
            casterBounds.extend(bounds);
            const glm::dvec4 centre = frame.view * glm::dvec4(bounds.center(), 1.0);
            item.viewDepth = -centre.z;
            item.blended = gpuScene.material(primitive.material).alphaMode == AlphaMode::Blend;
            (item.blended ? mBlended : items).push_back(item);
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

} // namespace penumbra
