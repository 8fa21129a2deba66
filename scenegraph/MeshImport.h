#pragma once
// Internal to the loader: glTF meshes and their primitives: vertex attributes, indices, morph
// targets, the mode (strips, fans and loops become lists), and what glTF says a viewer must
// add (flat normals where NORMAL is missing, tangents where a normal map needs them).

#include "AccessorReader.h"
#include "Scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

// Every mesh of the model; a primitive without POSITION, or with too few elements for one point,
// line or triangle, is skipped with a warning (and a list's incomplete last line or triangle
// dropped with one). Throws LoadError naming mesh, primitive and attribute for a count other
// than POSITION's, a non-finite position, an index past the vertex count or a material that
// does not exist.
// `progress` (may be null) steps once per mesh, and a cancelled load stops there.
[[nodiscard]] std::vector<Mesh> importMeshes(const tinygltf::Model& model,
                                             const AccessorReader& accessors,
                                             const std::vector<Material>& materials,
                                             std::vector<std::string>& warnings,
                                             LoadProgress* progress);

} // namespace penumbra
