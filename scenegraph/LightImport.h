#pragma once
// Internal to the loader: KHR_lights_punctual lights (directional, point, spot).

#include "Light.h"

#include <tiny_gltf.h>

#include <vector>

namespace penumbra {

// Every light of the model. Throws LoadError naming the light and the values for an unknown
// type, a negative or non-finite intensity or spot cone angles outside 0 <= inner <= outer <=
// pi/2.
[[nodiscard]] std::vector<Light> importLights(const tinygltf::Model& model);

} // namespace penumbra
