#pragma once
// Bounds of geometry as it is drawn now, not as the file stores it: a skinned primitive posed by
// its joints, a morphed one displaced by its weights, an instanced one at every instance. Used
// for culling, shadow fitting and framing.
//
// Skinned bounds are joint bounds: each joint's box of the vertices it moves (precomputed once)
// transformed by that joint's matrix, all joined. A skinned vertex is a convex combination
// (weights >= 0 summing to 1, as glTF requires) of its joints' transforms of it, each inside its
// joint's transformed box, so the union holds every posed vertex; it costs one box transform per
// joint per frame instead of one per vertex.

#include "Scene.h"

#include <glm/glm.hpp>

#include <span>

namespace penumbra {

// Fills p.jointBounds (from p.influences) and p.targetBounds (from the POSITION targets).
void computeDeformationBounds(Primitive& p);

// The box any vertex of p may move by under these morph weights: sum_t w_t * targetBounds[t]
// (the interval flipped for a negative weight); a zero box for no targets or weights.
Aabb morphGrowth(const Primitive& p, std::span<const float> weights);

// The bounds of skinned primitive p, its morph displacement grown by `growth`, in the frame
// that `toFrame` maps world coordinates to, with the joints' world matrices `jointWorld`
// (indexed by node).
Aabb skinnedBounds(const Primitive& p, const Skin& skin, const std::vector<glm::dmat4>& jointWorld,
                   const glm::dmat4& toFrame, const Aabb& growth);

// The model-space bounds of p on node `node` as drawn now, for a node that is not skinned:
// p.bounds grown by the node's morph weights, joined over the node's instance matrices.
Aabb rigidPrimitiveBounds(const Primitive& p, const Node& node);

// True when node `id`'s mesh is drawn deformed (a skin, morph targets or instances), i.e. when
// its bounds are not the mesh's bounds under its world matrix.
bool drawnDeformed(const Scene& scene, NodeId id);

} // namespace penumbra
