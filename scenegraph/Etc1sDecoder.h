#pragma once
// Internal to the KTX2 decoder: ETC1S slices with their BasisLZ global data (the KTX 2.0
// specification's BasisLZ section) to RGBA8.

#include "Ktx2Container.h"
#include "Ktx2Decoder.h"

namespace penumbra {

[[nodiscard]] std::string decodeEtc1sLevel(const Ktx2Texture& texture, uint32_t level,
                                           std::vector<Ktx2Image>& images);

} // namespace penumbra
