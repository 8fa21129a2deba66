// penumbra-view-image-compare: compares two images (or a region of them) per 8-bit channel,
// or per float channel for two .exr files (linear values, 1/255 counted as one level), and
// prints max, mean and the share of pixels that differ by more than one level.
//
//     penumbra-view-image-compare a.png b.png --max 80 --mean 0.3 [--region X0 Y0 X1 Y1]
//     penumbra-view-image-compare a.png b.png --expect-different 10 --region 0 0 240 240
//
// The first form passes when both limits hold; the second when the mean difference is at
// least the given value (e.g. "the panel is drawn there").

#include "render/image/ImageIo.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <vector>

using namespace penumbra;

int main(int argc, char** argv) {
    CLI::App app{"Compare two images per channel"};
    std::string first, second;
    double maxLimit = 0.0, meanLimit = 0.0, expectDifferent = -1.0;
    std::vector<int> region;
    app.add_option("first", first)->required();
    app.add_option("second", second)->required();
    app.add_option("--max", maxLimit, "largest allowed channel difference in 8-bit levels");
    app.add_option("--mean", meanLimit, "largest allowed mean channel difference");
    app.add_option("--expect-different", expectDifferent,
                   "pass only when the mean difference is at least this");
    app.add_option("--region", region, "X0 Y0 X1 Y1 (pixels, end exclusive)")->expected(4);
    CLI11_PARSE(app, argc, argv);

    const bool exr = std::filesystem::path(first).extension() == ".exr";
    std::string error;
    int width = 0, height = 0;
    std::vector<double> a, b; // RGB only: the window's alpha means nothing
    const auto load = [&](const std::string& path, std::vector<double>& out) {
        if (exr) {
            auto image = readImageF(path, error);
            if (!image)
                return false;
            width = image->width, height = image->height;
            for (size_t i = 0; i < image->pixels.size(); ++i)
                if (i % 4 != 3)
                    out.push_back(image->pixels[i] * 255.0);
        } else {
            auto image = readImage8(path, error);
            if (!image)
                return false;
            width = image->width, height = image->height;
            for (size_t i = 0; i < image->pixels.size(); ++i)
                if (i % 4 != 3)
                    out.push_back(image->pixels[i]);
        }
        return true;
    };
    if (!load(first, a)) {
        std::cerr << "error: " << error << "\n";
        return 1;
    }
    const int firstWidth = width, firstHeight = height;
    if (!load(second, b)) {
        std::cerr << "error: " << error << "\n";
        return 1;
    }
    if (width != firstWidth || height != firstHeight) {
        std::cerr << "error: " << first << " is " << firstWidth << "x" << firstHeight << " but "
                  << second << " is " << width << "x" << height << "\n";
        return 1;
    }
    int x0 = 0, y0 = 0, x1 = width, y1 = height;
    if (region.size() == 4)
        x0 = region[0], y0 = region[1], x1 = std::min(region[2], width),
        y1 = std::min(region[3], height);
    if (x0 < 0 || y0 < 0 || x0 >= x1 || y0 >= y1) {
        std::cerr << "error: empty region " << x0 << " " << y0 << " " << x1 << " " << y1 << "\n";
        return 1;
    }

    const double oneLevel = 1.0;
    double maximum = 0.0, sum = 0.0;
    size_t differing = 0, pixels = 0;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) {
            bool pixelDiffers = false;
            for (int c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * width + x) * 3 + c;
                const double d = std::abs(a[i] - b[i]);
                maximum = std::max(maximum, d);
                sum += d;
                pixelDiffers |= d > oneLevel;
            }
            differing += pixelDiffers;
            ++pixels;
        }
    }
    const double mean = sum / double(pixels * 3);
    std::printf("region %d %d %d %d: max %.4g, mean %.4g, %.2f%% of pixels over one level\n", x0,
                y0, x1, y1, maximum, mean, 100.0 * double(differing) / double(pixels));
    if (expectDifferent >= 0.0) {
        if (mean < expectDifferent) {
            std::printf("FAIL: expected a mean difference of at least %g\n", expectDifferent);
            return 1;
        }
        return 0;
    }
    if (maximum > maxLimit || mean > meanLimit) {
        std::printf("FAIL: limits are max %g, mean %g\n", maxLimit, meanLimit);
        return 1;
    }
    return 0;
}
