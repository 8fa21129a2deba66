#pragma once
// Internal to the loader: KHR_lights_punctual lights (directional, point, spot).

#include "Ids.h"
#include "Light.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

struct ImportedLights {
    std::vector<Light> lights;
    // By the file's light index: its light in `lights`, invalid for an ignored one.
    std::vector<LightId> byFileIndex;
};

// Every light of the model. A light of a type the extension does not define is ignored with
// a warning (the extension's type list may grow; the validator has VALUE_NOT_IN_LIST as a
// warning), and so are the nodes' references to it. Throws LoadError naming the light and the
// values for a negative or non-finite intensity or spot cone angles outside
// 0 <= inner <= outer <= pi/2.
[[nodiscard]] ImportedLights importLights(const tinygltf::Model& model,
                                          std::vector<std::string>& warnings);

} // namespace penumbra
