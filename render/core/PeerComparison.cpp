#include "render/core/PeerComparison.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

namespace penumbra {

namespace {

double srgbToLinear(uint8_t v) {
    const double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Rec. 709 / sRGB luminance weights.
constexpr double kLuma[3] = {0.2126, 0.7152, 0.0722};

std::vector<double> lumaPlane(const RgbaImage8& image) {
    std::vector<double> plane(size_t(image.width) * image.height);
    for (size_t i = 0; i < plane.size(); ++i) {
        const uint8_t* p = &image.pixels[i * 4];
        plane[i] = (kLuma[0] * p[0] + kLuma[1] * p[1] + kLuma[2] * p[2]) / 255.0;
    }
    return plane;
}

double psnrOf(double squaredDifference, size_t values) {
    const double meanSquared = values ? squaredDifference / double(values) : 0.0;
    return meanSquared > 0.0 ? 10.0 * std::log10(1.0 / meanSquared)
                             : std::numeric_limits<double>::infinity();
}

// The smallest squared RGB difference (0..1 per channel) between `from`'s pixel (x, y) and the
// pixels of `to` in the 3x3 neighbourhood of (x, y).
double nearestSquaredDifference(const RgbaImage8& from, const RgbaImage8& to, int x, int y) {
    const uint8_t* p = from.at(x, y);
    double best = std::numeric_limits<double>::infinity();
    for (int ny = std::max(0, y - 1); ny <= std::min(to.height - 1, y + 1); ++ny)
        for (int nx = std::max(0, x - 1); nx <= std::min(to.width - 1, x + 1); ++nx) {
            const uint8_t* q = to.at(nx, ny);
            double sum = 0.0;
            for (int c = 0; c < 3; ++c) {
                const double d = (int(p[c]) - int(q[c])) / 255.0;
                sum += d * d;
            }
            best = std::min(best, sum);
        }
    return best;
}

void requireSameSize(const RgbaImage8& a, const RgbaImage8& b) {
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("images differ in size: " + std::to_string(a.width) + "x" +
                                    std::to_string(a.height) + " and " + std::to_string(b.width) +
                                    "x" + std::to_string(b.height));
}

} // namespace

std::vector<uint8_t> modelMask(const RgbaImage8& ours, const RgbaImage8& peer,
                               const uint8_t background[3], int threshold) {
    requireSameSize(ours, peer);
    std::vector<uint8_t> mask(size_t(ours.width) * ours.height, 0);
    for (size_t i = 0; i < mask.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            if (std::abs(int(ours.pixels[i * 4 + c]) - int(background[c])) > threshold ||
                std::abs(int(peer.pixels[i * 4 + c]) - int(background[c])) > threshold)
                mask[i] = 1;
        }
    }
    return mask;
}

PeerFigures comparePeer(const RgbaImage8& ours, const RgbaImage8& peer,
                        const std::vector<uint8_t>& mask) {
    requireSameSize(ours, peer);
    const int w = ours.width, h = ours.height;
    if (mask.size() != size_t(w) * h)
        throw std::invalid_argument("mask has " + std::to_string(mask.size()) + " entries for " +
                                    std::to_string(w) + "x" + std::to_string(h) + " pixels");
    PeerFigures f;
    double ourSum[3] = {}, peerSum[3] = {}, squaredDifference = 0.0, tolerantDifference = 0.0;
    for (size_t i = 0; i < mask.size(); ++i) {
        if (!mask[i])
            continue;
        ++f.maskedPixels;
        for (int c = 0; c < 3; ++c) {
            ourSum[c] += srgbToLinear(ours.pixels[i * 4 + c]);
            peerSum[c] += srgbToLinear(peer.pixels[i * 4 + c]);
            const double d = (int(ours.pixels[i * 4 + c]) - int(peer.pixels[i * 4 + c])) / 255.0;
            squaredDifference += d * d;
        }
        const int x = int(i % size_t(w)), y = int(i / size_t(w));
        tolerantDifference += std::max(nearestSquaredDifference(ours, peer, x, y),
                                       nearestSquaredDifference(peer, ours, x, y));
    }
    f.psnr = psnrOf(squaredDifference, 3 * f.maskedPixels);
    f.psnrWithin1px = psnrOf(tolerantDifference, 3 * f.maskedPixels);
    if (f.maskedPixels == 0)
        return f;
    double ourLuminance = 0.0, peerLuminance = 0.0;
    for (int c = 0; c < 3; ++c) {
        f.ourMean[c] = ourSum[c] / double(f.maskedPixels);
        f.peerMean[c] = peerSum[c] / double(f.maskedPixels);
        f.channelRatio[c] = f.peerMean[c] > 0.0 ? f.ourMean[c] / f.peerMean[c] : 0.0;
        ourLuminance += kLuma[c] * f.ourMean[c];
        peerLuminance += kLuma[c] * f.peerMean[c];
    }
    f.luminanceRatio = peerLuminance > 0.0 ? ourLuminance / peerLuminance : 0.0;

    const std::vector<double> x = lumaPlane(ours), y = lumaPlane(peer);
    constexpr int kWindow = 8;
    constexpr double kC1 = 0.01 * 0.01, kC2 = 0.03 * 0.03;
    double ssimSum = 0.0;
    size_t windows = 0;
    for (int top = 0; top + kWindow <= h; ++top) {
        for (int left = 0; left + kWindow <= w; ++left) {
            const int cx = left + kWindow / 2, cy = top + kWindow / 2;
            if (!mask[size_t(cy) * w + cx])
                continue;
            double mx = 0, my = 0, xx = 0, yy = 0, xy = 0;
            for (int j = 0; j < kWindow; ++j) {
                for (int i = 0; i < kWindow; ++i) {
                    const size_t k = size_t(top + j) * w + (left + i);
                    mx += x[k];
                    my += y[k];
                    xx += x[k] * x[k];
                    yy += y[k] * y[k];
                    xy += x[k] * y[k];
                }
            }
            const double n = kWindow * kWindow;
            mx /= n;
            my /= n;
            const double vx = xx / n - mx * mx, vy = yy / n - my * my, cxy = xy / n - mx * my;
            ssimSum += ((2 * mx * my + kC1) * (2 * cxy + kC2)) /
                       ((mx * mx + my * my + kC1) * (vx + vy + kC2));
            ++windows;
        }
    }
    f.ssim = windows ? ssimSum / double(windows) : 0.0;
    return f;
}

std::string PeerFigures::summary() const {
    char line[240];
    std::snprintf(line, sizeof line,
                  "mask %zu px, luminance %.3f, R %.3f G %.3f B %.3f, SSIM %.3f, PSNR %.2f dB "
                  "(%.2f within 1 px)",
                  maskedPixels, luminanceRatio, channelRatio[0], channelRatio[1], channelRatio[2],
                  ssim, psnr, psnrWithin1px);
    return line;
}

} // namespace penumbra
