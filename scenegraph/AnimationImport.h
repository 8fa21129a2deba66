#pragma once
// Internal to the loader: glTF animations, their samplers (key times, values, interpolation)
// and channels (target node and path).

#include "AccessorReader.h"
#include "Scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

// Appends every animation of the model to scene.animations (its nodes already imported). A
// node animated although it has a matrix gets the matrix split into TRS, with a warning; a
// channel without a target node or with an unsupported path is ignored with a warning. Throws
// LoadError naming animation, sampler or channel for an unknown interpolation, key times that
// are empty, not finite or not increasing, an output count or component count that does not
// fit, a non-finite value, or a target node or sampler that does not exist.
void importAnimations(const tinygltf::Model& model, const AccessorReader& accessors, Scene& scene,
                      std::vector<std::string>& warnings);

} // namespace penumbra
