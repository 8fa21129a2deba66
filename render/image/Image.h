#pragma once
// Images as the renderer reads them back and the tests compare them: RGBA, rows top to bottom
// (image-file order, not GL's bottom-up order; flipRows converts).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace penumbra {

// 8-bit RGBA holding sRGB-encoded values (the display target).
struct RgbaImage8 {
    int width = 0, height = 0;
    std::vector<uint8_t> pixels; // width * height * 4

    const uint8_t* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

// Float RGBA holding linear values (HDR colour), or velocity in .r/.g.
struct RgbaImageF {
    int width = 0, height = 0;
    std::vector<float> pixels; // width * height * 4

    const float* at(int x, int y) const { return &pixels[(size_t(y) * width + x) * 4]; }
};

// Reverses the row order in place: GL reads rows bottom-up, images hold them top-down. Throws
// std::invalid_argument when pixels.size() is not width * height * 4.
void flipRows(RgbaImage8& image);
void flipRows(RgbaImageF& image);

} // namespace penumbra
