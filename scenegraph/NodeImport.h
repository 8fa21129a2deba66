#pragma once
// Internal to the loader: glTF nodes (local transform, what they carry, EXT_mesh_gpu_instancing),
// their hierarchy, and the glTF scenes that list root nodes.

#include "AccessorReader.h"
#include "Scene.h"

#include <tiny_gltf.h>

#include <vector>

namespace penumbra {

// Adds every node of the model to `scene` (whose meshes, cameras and lights are already
// imported; `lightByFileIndex` maps the file's light indices to the scene's, see
// ImportedLights) and links the children lists. Throws LoadError naming the node for a non-finite
// or zero-quaternion transform, a mesh, skin, camera, light or child that does not exist, or a
// node with two parents.
void importNodes(const tinygltf::Model& model, const AccessorReader& accessors,
                 const std::vector<LightId>& lightByFileIndex, Scene& scene);

// Every glTF scene of the model; throws LoadError for a listed node at or beyond `nodeCount`.
[[nodiscard]] std::vector<SceneRoots> importSceneRoots(const tinygltf::Model& model,
                                                       size_t nodeCount);

} // namespace penumbra
