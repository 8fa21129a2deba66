#pragma once
// Internal to the loader: EXT_mesh_gpu_instancing. A node's TRANSLATION/ROTATION/SCALE
// accessors (float, or normalized integers where the extension allows them) become one
// instance -> node matrix T * R * S per instance.

#include "AccessorReader.h"

#include <tiny_gltf.h>

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace penumbra {

// Empty when the node has no EXT_mesh_gpu_instancing. Throws LoadError (naming the node and the
// attribute) for accessors of different counts, the wrong type or non-finite values.
[[nodiscard]] std::vector<glm::dmat4> importInstances(const tinygltf::Node& node,
                                                      const AccessorReader& accessors,
                                                      const std::string& where);

} // namespace penumbra
