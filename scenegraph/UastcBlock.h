#pragma once
// Internal to the KTX2 decoder: one UASTC block (Binomial's UASTC texture specification: 19
// modes of 4x4 LDR ASTC, each a 128-bit block) to 16 RGBA8 texels, rows top to bottom. The
// values are ASTC's own decode of the block (endpoints widened to 16 bits, 6-bit weights,
// linear, not sRGB, interpolation), which is what UASTC promises to equal.

#include <cstdint>
#include <string>

namespace penumbra {

// Writes 64 bytes (4 rows of 4 RGBA texels) to `rgba`, or returns why the block is not UASTC
// (the reserved mode, a partition pattern past the mode's table).
[[nodiscard]] std::string decodeUastcBlock(const uint8_t block[16], uint8_t rgba[64]);

// The block's mode, 0-18, or -1 for the reserved mode code.
[[nodiscard]] int uastcBlockMode(const uint8_t block[16]);

} // namespace penumbra
