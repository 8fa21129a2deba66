// penumbra-compare-peer: the figures of one model rendered by Penumbra and by a peer (three.js)
// with the same set-up, on the pixels the model covers (render/core/PeerComparison.h), and the
// pictures for the comparison page. Used by scripts/compare-threejs.sh.
//
//     penumbra-compare-peer ours.png peer.png --background 196 203 212 [--pair pair.png]
//         prints "mask=N luminance=L r=R g=G b=B ssim=S psnr=P psnr1px=Q ours=r,g,b peer=r,g,b"
//         (PSNRs in dB, "inf" when the masked pixels agree; psnr1px with a one-pixel tolerance)
//     penumbra-compare-peer --sheet sheet.png --columns 2 [--half] a.png b.png ...
//         tiles equally sized images, row by row (--half: each at half size)

#include "render/core/PeerComparison.h"
#include "render/image/ImageIo.h"

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

using namespace penumbra;

namespace {

std::optional<RgbaImage8> read(const std::string& file) {
    std::string error;
    auto image = readImage8(file, error);
    if (!image)
        std::cerr << error << "\n";
    return image;
}

// Half the size, each pixel the mean of a 2x2 block (odd last rows and columns dropped).
RgbaImage8 halved(const RgbaImage8& image) {
    RgbaImage8 half;
    half.width = image.width / 2;
    half.height = image.height / 2;
    half.pixels.resize(size_t(half.width) * half.height * 4);
    for (int y = 0; y < half.height; ++y)
        for (int x = 0; x < half.width; ++x)
            for (int c = 0; c < 4; ++c)
                half.pixels[(size_t(y) * half.width + x) * 4 + c] = uint8_t(
                    (image.at(2 * x, 2 * y)[c] + image.at(2 * x + 1, 2 * y)[c] +
                     image.at(2 * x, 2 * y + 1)[c] + image.at(2 * x + 1, 2 * y + 1)[c] + 2) /
                    4);
    return half;
}

// Images side by side in rows of `columns`; every image must have the first one's size.
std::optional<RgbaImage8> tile(const std::vector<RgbaImage8>& images, int columns) {
    const int w = images[0].width, h = images[0].height;
    const int rows = int((images.size() + size_t(columns) - 1) / size_t(columns));
    RgbaImage8 sheet;
    sheet.width = w * columns;
    sheet.height = h * rows;
    sheet.pixels.assign(size_t(sheet.width) * sheet.height * 4, 255);
    for (size_t n = 0; n < images.size(); ++n) {
        const RgbaImage8& image = images[n];
        if (image.width != w || image.height != h) {
            std::cerr << "image " << n << " is " << image.width << "x" << image.height
                      << ", the first is " << w << "x" << h << "\n";
            return std::nullopt;
        }
        const int x0 = int(n % size_t(columns)) * w, y0 = int(n / size_t(columns)) * h;
        for (int y = 0; y < h; ++y)
            std::copy_n(image.at(0, y), size_t(w) * 4,
                        &sheet.pixels[(size_t(y0 + y) * sheet.width + x0) * 4]);
    }
    return sheet;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Penumbra against a peer renderer, on the pixels the model covers"};
    std::string sheetFile, pairFile;
    int columns = 2;
    bool half = false;
    std::vector<std::string> inputs;
    std::vector<int> background{196, 203, 212}; // the three.js harness's, sRGB
    app.add_option("images", inputs, "ours.png peer.png, or the images of --sheet")->required();
    app.add_option("--background", background, "background colour, 8-bit sRGB")->expected(3);
    app.add_option("--pair", pairFile, "also write ours | peer side by side");
    app.add_option("--sheet", sheetFile, "tile the images into this file instead");
    app.add_option("--columns", columns, "images per row of --sheet")->check(CLI::Range(1, 64));
    app.add_flag("--half", half, "--sheet: halve every image first");
    if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
        return *exitCode;

    std::vector<RgbaImage8> images;
    for (const std::string& file : inputs) {
        auto image = read(file);
        if (!image)
            return 1;
        images.push_back(half && !sheetFile.empty() ? halved(*image) : std::move(*image));
    }
    if (!sheetFile.empty()) {
        auto sheet = tile(images, columns);
        if (!sheet)
            return 1;
        const std::string error = writeImage8(sheetFile, *sheet);
        if (!error.empty())
            std::cerr << error << "\n";
        return error.empty() ? 0 : 1;
    }
    if (images.size() != 2) {
        std::cerr << "give two images (ours, peer), got " << images.size() << "\n";
        return 2;
    }
    try {
        const uint8_t bg[3] = {uint8_t(background[0]), uint8_t(background[1]),
                               uint8_t(background[2])};
        const auto mask = modelMask(images[0], images[1], bg);
        const PeerFigures f = comparePeer(images[0], images[1], mask);
        std::printf("mask=%zu luminance=%.3f r=%.3f g=%.3f b=%.3f ssim=%.3f psnr=%.2f "
                    "psnr1px=%.2f ours=%.4f,%.4f,%.4f peer=%.4f,%.4f,%.4f\n",
                    f.maskedPixels, f.luminanceRatio, f.channelRatio[0], f.channelRatio[1],
                    f.channelRatio[2], f.ssim, f.psnr, f.psnrWithin1px, f.ourMean[0], f.ourMean[1],
                    f.ourMean[2], f.peerMean[0], f.peerMean[1], f.peerMean[2]);
    } catch (const std::exception& e) {
        std::cerr << e.what() << "\n";
        return 1;
    }
    if (!pairFile.empty()) {
        auto pair = tile(images, 2);
        const std::string error = pair ? writeImage8(pairFile, *pair) : "";
        if (!error.empty()) {
            std::cerr << error << "\n";
            return 1;
        }
    }
    return 0;
}
