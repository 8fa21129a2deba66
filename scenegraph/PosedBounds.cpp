#include "PosedBounds.h"

#include <algorithm>

namespace penumbra {

void computeDeformationBounds(Primitive& p) {
    p.jointBounds.clear();
    const uint32_t sets = p.influenceSets;
    for (size_t v = 0; sets > 0 && v < p.positions.size(); ++v) {
        for (uint32_t s = 0; s < sets; ++s) {
            const SkinInfluence& influence = p.influences[v * sets + s];
            for (int c = 0; c < 4; ++c) {
                if (influence.weights[c] == 0.0f)
                    continue;
                const uint32_t joint = influence.joints[c];
                if (joint >= p.jointBounds.size())
                    p.jointBounds.resize(size_t(joint) + 1);
                p.jointBounds[joint].extend(glm::dvec3(p.positions[v]));
            }
        }
    }
    p.targetBounds.assign(p.targets.size(), Aabb{});
    for (size_t t = 0; t < p.targets.size(); ++t) {
        Aabb& box = p.targetBounds[t];
        for (const glm::vec3& d : p.targets[t].positions)
            box.extend(glm::dvec3(d));
        if (box.empty())
            box.extend(glm::dvec3(0.0)); // a target without POSITION moves nothing
    }
}

Aabb morphGrowth(const Primitive& p, std::span<const float> weights) {
    Aabb growth;
    growth.extend(glm::dvec3(0.0));
    const size_t n = std::min(weights.size(), p.targetBounds.size());
    for (size_t t = 0; t < n; ++t) {
        const double w = weights[t];
        if (w == 0.0)
            continue;
        const Aabb& box = p.targetBounds[t];
        growth.min += w > 0.0 ? w * box.min : w * box.max;
        growth.max += w > 0.0 ? w * box.max : w * box.min;
    }
    return growth;
}

Aabb skinnedBounds(const Primitive& p, const Skin& skin, const std::vector<glm::dmat4>& jointWorld,
                   const glm::dmat4& toFrame, const Aabb& growth) {
    Aabb out;
    const size_t n = std::min(p.jointBounds.size(), skin.joints.size());
    for (size_t j = 0; j < n; ++j) {
        const Aabb& box = p.jointBounds[j];
        if (box.empty())
            continue;
        Aabb grown;
        grown.min = box.min + growth.min;
        grown.max = box.max + growth.max;
        const glm::dmat4 joint =
            toFrame * jointWorld[skin.joints[j].index()] * skin.inverseBindMatrices[j];
        out.extend(grown.transformed(joint));
    }
    return out;
}

Aabb rigidPrimitiveBounds(const Primitive& p, const Node& node) {
    Aabb box = p.bounds;
    if (p.morphed() && !box.empty()) {
        const Aabb growth = morphGrowth(p, node.weights);
        box.min += growth.min;
        box.max += growth.max;
    }
    if (node.instances.empty())
        return box;
    Aabb all;
    for (const glm::dmat4& instance : node.instances)
        all.extend(box.transformed(instance));
    return all;
}

bool drawnDeformed(const Scene& scene, NodeId id) {
    const Node& node = scene.node(id);
    if (!node.mesh.valid() || node.mesh.index() >= scene.meshes.size())
        return false;
    if (!node.instances.empty())
        return true;
    for (const Primitive& p : scene.meshes[node.mesh.index()].primitives) {
        if (p.morphed() || (p.skinned() && node.skin.valid()))
            return true;
    }
    return false;
}

} // namespace penumbra
