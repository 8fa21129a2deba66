#pragma once
// Internal to the loader: the tinygltf parse of the JSON that prepareTinygltfInput() rewrote.
// tinygltf reads external files only through the loader's callbacks (resources the loader
// resolved itself first, then files inside the asset's folder, each within the size limit; it
// never writes) and decodes images with ImageDecoder.h, where an image that does not decode is
// no parse failure: why it did not goes into TinygltfInput::imageProblem.

#include "GltfLoader.h"
#include "TinygltfInput.h"

#include <tiny_gltf.h>

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra {

// The parsed model (restoreAfterParse() not yet applied); external URIs resolve in `folder`.
// tinygltf's warnings are appended line by line; its errors throw one LoadError, lines joined
// by "; ".
[[nodiscard]] tinygltf::Model parseWithTinygltf(TinygltfInput& input,
                                                const std::filesystem::path& folder,
                                                const LoadOptions& options,
                                                std::vector<std::string>& warnings);

} // namespace penumbra
