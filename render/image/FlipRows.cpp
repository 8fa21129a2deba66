#include "render/image/Image.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace penumbra {

namespace {

template <typename Channel>
void swapRows(std::vector<Channel>& pixels, int width, int height) {
    const size_t row = size_t(std::max(width, 0)) * 4;
    if (width < 0 || height < 0 || pixels.size() != row * size_t(height))
        throw std::invalid_argument(
            "flipRows: a " + std::to_string(width) + "x" + std::to_string(height) +
            " image holds " + std::to_string(pixels.size()) + " values, not width * height * 4");
    for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom)
        std::swap_ranges(pixels.begin() + std::ptrdiff_t(size_t(top) * row),
                         pixels.begin() + std::ptrdiff_t(size_t(top + 1) * row),
                         pixels.begin() + std::ptrdiff_t(size_t(bottom) * row));
}

} // namespace

void flipRows(RgbaImage8& image) {
    swapRows(image.pixels, image.width, image.height);
}

void flipRows(RgbaImageF& image) {
    swapRows(image.pixels, image.width, image.height);
}

} // namespace penumbra
