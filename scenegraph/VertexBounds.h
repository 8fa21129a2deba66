#pragma once
// The exact bounds of the active scene as drawn now: every vertex morphed by its node's weights,
// skinned by its joints (or moved by the node's world matrix and each instance), in double.
// Scene::worldBounds() is the cheap, conservative box the renderer culls and fits shadows with
// (transformed boxes, joint boxes); this one costs a pass over every vertex, for tools that frame
// or report a model (penumbra-info), where it matches what glTF viewers compute from the
// vertices (three.js's Box3.setFromObject(model, precise)).

#include "Scene.h"

namespace penumbra {

Aabb exactWorldBounds(const Scene& scene);

} // namespace penumbra
