#include "render/DrawList.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

DrawList DrawList::build(GpuScene& gpuScene, const FrameContext& frame) {
    const Scene& scene = gpuScene.scene();
    DrawList list;
    std::vector<DrawItem> blended;
    for (NodeId id : scene.meshNodes()) {
        const Node& node = scene.node(id);
        if (!node.mesh.valid() || node.mesh.index() >= scene.meshes.size())
            continue;
        const glm::dmat4& world = scene.worldMatrix(id);
        // A zero scale (or a non-finite matrix) flattens the node to nothing: it has no area to
        // draw and no normal matrix (the inverse does not exist).
        const double determinant = glm::determinant(glm::dmat3(world));
        if (determinant == 0.0 || !std::isfinite(determinant))
            continue;
        for (const GpuPrimitive& primitive : gpuScene.mesh(node.mesh).primitives) {
            DrawItem item;
            item.node = id;
            item.primitive = &primitive;
            item.world = world;
            item.previousWorld = scene.previousWorldMatrix(id);
            const Aabb bounds = primitive.bounds.transformed(world);
            list.casterBounds.extend(bounds);
            const glm::dvec4 centre = frame.view * glm::dvec4(bounds.center(), 1.0);
            item.viewDepth = -centre.z;
            item.blended = gpuScene.material(primitive.material).alphaMode == AlphaMode::Blend;
            (item.blended ? blended : list.items).push_back(item);
        }
    }
    list.firstBlended = list.items.size();
    std::stable_sort(blended.begin(), blended.end(), [](const DrawItem& a, const DrawItem& b) {
        return a.viewDepth > b.viewDepth;
    });
    list.items.insert(list.items.end(), blended.begin(), blended.end());
    return list;
}

} // namespace penumbra
