#include "VertexBounds.h"

namespace penumbra {

namespace {

// Vertex v of p in its node's model space, displaced by the node's morph weights.
glm::dvec3 morphedPosition(const Primitive& p, const Node& node, size_t v) {
    glm::dvec3 position(p.positions[v]);
    const size_t targets = std::min(p.targets.size(), node.weights.size());
    for (size_t t = 0; t < targets; ++t) {
        const std::vector<glm::vec3>& displacements = p.targets[t].positions;
        if (node.weights[t] != 0.0f && v < displacements.size())
            position += double(node.weights[t]) * glm::dvec3(displacements[v]);
    }
    return position;
}

// Sum over the vertex's influences of weight x joint world x inverse bind (glTF 3.7.3.3),
// relative to `anchor`, as the renderer composes it (render/DrawList.cpp): weights that do not
// sum to exactly 1 then scale the vertex about the anchor, not about the world origin, which
// far from the origin would move it by (1 - sum) times its distance.
glm::dmat4 skinMatrix(const Primitive& p, const Skin& skin, const Scene& scene, size_t v,
                      const glm::dvec3& anchor) {
    glm::dmat4 matrix(0.0);
    for (uint32_t set = 0; set < p.influenceSets; ++set) {
        const SkinInfluence& influence = p.influences[v * p.influenceSets + set];
        for (int i = 0; i < 4; ++i) {
            const uint32_t joint = influence.joints[i];
            if (influence.weights[i] == 0.0f || joint >= skin.joints.size())
                continue;
            glm::dmat4 relative = scene.worldMatrix(skin.joints[joint]);
            relative[3] -= glm::dvec4(anchor, 0.0);
            matrix += double(influence.weights[i]) * relative * skin.inverseBindMatrices[joint];
        }
    }
    return matrix;
}

} // namespace

Aabb exactWorldBounds(const Scene& scene) {
    Aabb box;
    for (NodeId id : scene.activeNodes()) {
        const Node& node = scene.node(id);
        if (!node.mesh.valid() || node.mesh.index() >= scene.meshes.size())
            continue;
        const glm::dmat4& world = scene.worldMatrix(id);
        for (const Primitive& p : scene.meshes[node.mesh.index()].primitives) {
            const bool skinned = p.skinned() && node.skin.valid() &&
                                 node.skin.index() < scene.skins.size() &&
                                 !scene.skins[node.skin.index()].joints.empty();
            // The renderer's anchor: the first joint's position.
            const glm::dvec3 anchor =
                skinned ? glm::dvec3(scene.worldMatrix(scene.skins[node.skin.index()].joints[0])[3])
                        : glm::dvec3(0.0);
            for (size_t v = 0; v < p.positions.size(); ++v) {
                const glm::dvec4 local(morphedPosition(p, node, v), 1.0);
                if (skinned) {
                    // glTF: a skinned mesh ignores its node's transform.
                    box.extend(anchor + glm::dvec3(skinMatrix(p, scene.skins[node.skin.index()],
                                                              scene, v, anchor) *
                                                   local));
                } else if (node.instances.empty()) {
                    box.extend(glm::dvec3(world * local));
                } else {
                    for (const glm::dmat4& instance : node.instances)
                        box.extend(glm::dvec3(world * instance * local));
                }
            }
        }
    }
    return box;
}

} // namespace penumbra
