#pragma once
// Building one scene out of others: the benchmark's stress scene is a grid of sample models, and
// tests place several files side by side. Appending copies the source's data (meshes, materials,
// textures, images, animations, skins) once; instancing adds another copy of the node tree that
// shares the meshes already appended, so a grid of 20 helmets uploads one helmet (each copy has
// its own skins, their joints its own nodes).
//
//     Scene stress;
//     SceneAsset helmet = appendScene(stress, loadGltf("DamagedHelmet.glb").value());
//     for (...) instantiate(stress, helmet, placement);
//     stress.finalize();

#include "Scene.h"

#include <glm/glm.hpp>

#include <string>

namespace penumbra {

// What appendScene() put into the target: enough to instantiate it again.
struct SceneAsset {
    std::vector<NodeId> sourceRoots;     // the source's active-scene roots, as target node ids
    size_t firstNode = 0, nodeCount = 0; // the appended nodes: [first, first + count)
    size_t firstAnimation = 0, animationCount = 0; // the appended animations
    size_t firstSkin = 0, skinCount = 0;           // the appended skins
    NodeId root;                                   // the placement node above sourceRoots
};

// Appends the source's active scene under a new node `name` with local matrix `placement`: a
// child of `parent` when given, else a root of the target's first glTF scene (created when it
// has none). Cameras and lights come
// along when `withCamerasAndLights` (a stress grid usually wants neither). Call
// target.finalize() after the last append or instantiate.
SceneAsset appendScene(Scene& target, const Scene& source, const glm::dmat4& placement,
                       const std::string& name, bool withCamerasAndLights = false,
                       NodeId parent = NodeId::invalid());

// Another copy of an appended asset's nodes under a new placement node, sharing its meshes, with
// its own copy of the asset's animations (retargeted to the new nodes), so every instance moves.
SceneAsset instantiate(Scene& target, const SceneAsset& asset, const glm::dmat4& placement,
                       const std::string& name, NodeId parent = NodeId::invalid());

} // namespace penumbra
