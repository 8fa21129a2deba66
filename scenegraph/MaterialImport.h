#pragma once
// Internal to the loader: glTF materials (metallic-roughness factors and textures, alpha mode,
// KHR_materials_* and KHR_texture_transform), and which colour space each image is used in.

#include "Scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

// Every material of the model. Texture references are checked against `textures`; each
// image a material samples gets its colour space in `images` (sRGB for base colour, emissive
// and specular colour, linear for the rest, Mixed when both). Throws LoadError naming the
// material and the slot for a texture that does not exist or an extension's texture index
// that is not one; unsupported values are warnings.
[[nodiscard]] std::vector<Material> importMaterials(const tinygltf::Model& model,
                                                    const std::vector<Texture>& textures,
                                                    std::vector<Image>& images,
                                                    std::vector<std::string>& warnings);

// KHR_materials_variants' names (the root extension's `variants`), in order; a variant without
// a string name is named by its index, with a warning.
[[nodiscard]] std::vector<std::string>
importMaterialVariantNames(const tinygltf::Model& model, std::vector<std::string>& warnings);

} // namespace penumbra
