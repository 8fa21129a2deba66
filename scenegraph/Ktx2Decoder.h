#pragma once
// Decodes a KTX 2.0 texture with a Basis Universal payload (KHR_texture_basisu) to RGBA8:
// UASTC blocks (UastcBlock.h) or ETC1S slices (Etc1sDecoder.h), every level, layer and face.

#include "Ktx2Container.h"

#include <string>
#include <vector>

namespace penumbra {

struct Ktx2Image {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba; // straight alpha, rows top to bottom
};

// The images of `level`, by layer then face; returns why it cannot decode ("" on success).
[[nodiscard]] std::string decodeKtx2Level(const Ktx2Texture& texture, uint32_t level,
                                          std::vector<Ktx2Image>& images);

} // namespace penumbra
