// The figures of render/core/PeerComparison.h on images made by hand (no GL context): which
// pixels the mask takes, the PSNR over them against the value worked out from its formula, and
// what the one-pixel tolerance forgives (an edge moved by a pixel) and what it does not.

#include "render/core/PeerComparison.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

using namespace penumbra;

namespace {

RgbaImage8 filled(int width, int height, const uint8_t rgb[3]) {
    RgbaImage8 image;
    image.width = width;
    image.height = height;
    image.pixels.resize(size_t(width) * height * 4);
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        image.pixels[i] = rgb[0];
        image.pixels[i + 1] = rgb[1];
        image.pixels[i + 2] = rgb[2];
        image.pixels[i + 3] = 255;
    }
    return image;
}

void setPixel(RgbaImage8& image, int x, int y, uint8_t r, uint8_t g, uint8_t b) {
    uint8_t* p = &image.pixels[(size_t(y) * image.width + x) * 4];
    p[0] = r;
    p[1] = g;
    p[2] = b;
}

} // namespace

TEST_SUITE("render_core") {

    TEST_CASE("peer figures: PSNR over the masked pixels only") {
        const uint8_t background[3] = {196, 203, 212};
        RgbaImage8 a = filled(4, 1, background), b = filled(4, 1, background);
        setPixel(a, 0, 0, 100, 100, 100); // the model in both, one channel 10 levels apart
        setPixel(b, 0, 0, 110, 100, 100);
        setPixel(a, 1, 0, 50, 60, 70); // the model in both, equal
        setPixel(b, 1, 0, 50, 60, 70);
        setPixel(b, 2, 0, 198, 205, 214); // 2 levels off the background: not the model
        const std::vector<uint8_t> mask = modelMask(a, b, background);
        CHECK(mask == std::vector<uint8_t>{1, 1, 0, 0});
        const PeerFigures f = comparePeer(a, b, mask);
        CHECK(f.maskedPixels == 2);
        // Six channel values, one of them (10/255) off: MSE = (10/255)^2 / 6.
        const double expected = 10.0 * std::log10(6.0 * 255.0 * 255.0 / 100.0);
        CHECK(f.psnr == doctest::Approx(expected).epsilon(1e-12));
        CHECK(f.psnr == doctest::Approx(35.9123).epsilon(1e-5));

        const PeerFigures same = comparePeer(a, a, modelMask(a, a, background));
        CHECK(same.psnr == std::numeric_limits<double>::infinity());
    }

    TEST_CASE("peer figures: the one-pixel tolerance forgives a moved edge, not a colour") {
        const uint8_t background[3] = {196, 203, 212};
        // A 3x3 grey square at x 2..4 in one image and at x 3..5 in the other (8x5 images).
        RgbaImage8 a = filled(8, 5, background), b = filled(8, 5, background);
        for (int y = 1; y <= 3; ++y)
            for (int x = 0; x < 3; ++x) {
                setPixel(a, 2 + x, y, 90, 90, 90);
                setPixel(b, 3 + x, y, 90, 90, 90);
            }
        const PeerFigures moved = comparePeer(a, b, modelMask(a, b, background));
        CHECK(moved.maskedPixels == 12);
        // Plain: the two columns that differ, 6 pixels fully between grey and background.
        const double edge =
            (std::pow(196 - 90, 2) + std::pow(203 - 90, 2) + std::pow(212 - 90, 2)) /
            (255.0 * 255.0);
        CHECK(moved.psnr == doctest::Approx(10.0 * std::log10(36.0 / (6.0 * edge))));
        // Within a pixel every pixel finds its own colour next door.
        CHECK(moved.psnrWithin1px == std::numeric_limits<double>::infinity());

        // Moved by two pixels: the column that now lies two away from both finds no match.
        RgbaImage8 far = filled(8, 5, background);
        for (int y = 1; y <= 3; ++y)
            for (int x = 0; x < 3; ++x)
                setPixel(far, 4 + x, y, 90, 90, 90);
        const PeerFigures twoAway = comparePeer(a, far, modelMask(a, far, background));
        CHECK(twoAway.maskedPixels == 15);
        // Columns 2 (in a only) and 6 (in far only) are two pixels from the other's grey (6
        // pixels); so are columns 3 and 5 of the middle row, whose neighbourhoods in the other
        // image are all grey where they are background or all background where they are grey.
        CHECK(twoAway.psnrWithin1px == doctest::Approx(10.0 * std::log10(45.0 / (8.0 * edge))));

        // A colour change inside the square counts the same with and without the tolerance.
        RgbaImage8 tinted = a;
        for (int y = 1; y <= 3; ++y)
            for (int x = 2; x <= 4; ++x)
                setPixel(tinted, x, y, 100, 90, 90);
        const PeerFigures colour = comparePeer(a, tinted, modelMask(a, tinted, background));
        CHECK(colour.psnrWithin1px == doctest::Approx(colour.psnr));
        CHECK(colour.psnr == doctest::Approx(10.0 * std::log10(3.0 * 255.0 * 255.0 / 100.0)));
    }
}
