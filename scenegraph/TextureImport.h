#pragma once
// Internal to the loader: glTF images (as the image callback decoded them) and textures with
// their samplers.

#include "Scene.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

// Every image of the model: its name, where it came from (for messages), its size and its
// RGBA8 pixels when they decoded (an image that did not decode keeps no pixels). `problems`
// (TinygltfInput::imageProblem) says why an image has none; that is a warning here unless
// only textures' EXT_texture_avif/webp or KHR_texture_basisu name the image (importTextures()
// reports those).
[[nodiscard]] std::vector<Image> importImages(const tinygltf::Model& model,
                                              const std::vector<std::string>& problems,
                                              std::vector<std::string>& warnings);

// Every texture of the model, each with the image it draws: its EXT_texture_avif source, else
// its EXT_texture_webp source, else its KHR_texture_basisu (KTX2) source, else its own source,
// taking the first that decoded. An
// extension image passed over is a warning naming the texture, the image, why, and what is
// used instead; it is a LoadError when the file requires that extension. Throws LoadError
// naming the texture for a sampler that does not exist; a texture without any image is a
// warning (drawn without it).
[[nodiscard]] std::vector<Texture> importTextures(const tinygltf::Model& model,
                                                  const std::vector<std::string>& imageProblems,
                                                  std::vector<std::string>& warnings);

// A glTF sampler's filter and wrap numbers as a Sampler; unset or unknown numbers give glTF's
// defaults as the viewer picks them (linear, trilinear mipmaps, repeat).
Sampler convertSampler(const tinygltf::Sampler& sampler);

} // namespace penumbra
