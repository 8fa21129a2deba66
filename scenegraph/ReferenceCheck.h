#pragma once
// Internal to the loader: every index in the glTF JSON must name an object that exists (the
// glTF-Validator's UNRESOLVED_REFERENCE), checked on the raw JSON before tinygltf, so a bad
// index is one message that says where it is, whatever part of the loader would read it.

#include <nlohmann/json.hpp>

namespace penumbra {

// Throws LoadError naming the first unresolved reference, e.g.
// "mesh 0 primitive 1: material 4 does not exist (2 materials)".
void checkReferences(const nlohmann::json& doc);

} // namespace penumbra
