#pragma once
// Internal to the loader: glTF skins, the JOINTS_n/WEIGHTS_n vertex attributes and the check
// that every skinned primitive's joint indices exist in the skin of each node that uses it.

#include "AccessorReader.h"
#include "Scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

// Every skin of the model; joints and skeleton checked against `nodeCount`, the inverse bind
// matrices' accessor against the joint count.
[[nodiscard]] std::vector<Skin> importSkins(const tinygltf::Model& model,
                                            const AccessorReader& accessors, size_t nodeCount);

// Reads every JOINTS_n/WEIGHTS_n pair of `src` into p.influences (p.positions already read). Throws
// LoadError naming the attribute for a missing partner, a count other than POSITION's, a joint
// component type other than unsigned byte/short or a weight type other than float or normalized
// unsigned byte/short.
void importSkinAttributes(const tinygltf::Model& model, const tinygltf::Primitive& src,
                          const AccessorReader& accessors, Primitive& p, const std::string& where);

// Every node with a mesh and a skin: each primitive's joint indices with a nonzero weight are
// below the skin's joint count (zero-weight indices out of range are set to 0, so the GPU never
// reads outside the joint array). Throws LoadError naming node, primitive, vertex and joint.
void checkSkinnedMeshes(Scene& scene);

} // namespace penumbra
