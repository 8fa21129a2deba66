#pragma once
// Figures for a side-by-side of one model rendered by Penumbra and by a peer renderer (three.js)
// with the same camera, sun and background: measured only on the pixels the model covers, so
// the background does not dominate. scripts/compare-threejs.sh prints them for every sample
// model; tests/gl/PeerComparisonGLTest.cpp holds eleven to the target (tests/gl/PeerTargets.h).

#include "render/image/Image.h"

#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

struct PeerFigures {
    size_t maskedPixels = 0;     // pixels the model covers in either image
    double luminanceRatio = 0.0; // mean linear luminance, ours / peer's
    double channelRatio[3] = {}; // mean linear R, G, B, ours / peer's
    double ourMean[3] = {};      // mean linear R, G, B of ours on the mask
    double peerMean[3] = {};     // the same of the peer's
    double ssim = 0.0;           // mean SSIM of the sRGB luma over the mask
    // PSNR of the 8-bit sRGB R, G and B (as 0..1) over the mask, dB: 10 log10(1 / mean squared
    // difference); infinity when the images agree there (or nothing is masked).
    double psnr = 0.0;
    // The same with a one-pixel tolerance: a pixel's error is the smallest squared difference to
    // the other image's pixels in its 3x3 neighbourhood, the larger of the two directions. An
    // edge that moved by less than a pixel (a silhouette or shadow-boundary pixel whose centre
    // fell on the other side, which one flipped pixel of a small model takes PSNR to ~34 dB)
    // costs nothing; a change of colour, or anything that moved further, counts in full.
    double psnrWithin1px = 0.0;
    // "mask 1234 px, luminance 0.97, R 0.95 G 0.98 B 1.01, SSIM 0.61, PSNR 31.2 dB (42.0 within
    // 1 px)"
    std::string summary() const;
};

// The mask: a pixel belongs to the model when, in either image, a channel differs from the
// background colour (8-bit sRGB) by more than `threshold` levels. Both images must have the
// same size (throws std::invalid_argument naming both sizes).
std::vector<uint8_t> modelMask(const RgbaImage8& ours, const RgbaImage8& peer,
                               const uint8_t background[3], int threshold = 3);

// The figures on that mask. SSIM (Wang et al. 2004) uses an 8x8 window moved one pixel at a
// time, C1 = (0.01)^2, C2 = (0.03)^2 on luma in 0..1; a window counts when its centre pixel
// is in the mask.
PeerFigures comparePeer(const RgbaImage8& ours, const RgbaImage8& peer,
                        const std::vector<uint8_t>& mask);

} // namespace penumbra
