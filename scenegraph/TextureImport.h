#pragma once
// Internal to the loader: glTF images (as the image callback decoded them) and textures with
// their samplers.

#include "Scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

// Every image of the model: its name, where it came from (for messages), its size and its
// RGBA8 pixels when they decoded (an image that did not decode keeps no pixels).
[[nodiscard]] std::vector<Image> importImages(const tinygltf::Model& model);

// Every texture of the model. Throws LoadError naming the texture for a source image at or
// beyond `imageCount` or a sampler that does not exist; a texture without a source is a
// warning (drawn without it).
[[nodiscard]] std::vector<Texture> importTextures(const tinygltf::Model& model, size_t imageCount,
                                                  std::vector<std::string>& warnings);

// A glTF sampler's filter and wrap numbers as a Sampler; unset or unknown numbers give glTF's
// defaults as the viewer picks them (linear, trilinear mipmaps, repeat).
Sampler convertSampler(const tinygltf::Sampler& sampler);

} // namespace penumbra
