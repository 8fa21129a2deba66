#pragma once
// Compares a rendered 8-bit image with a reference (OpenImageIO's ImageBufAlgo::compare on the
// R, G and B channels, values 0..1) and draws a heat map of the difference. docs/scene-tests.md
// explains the metrics and the default tolerances.
//
//     std::string error;
//     auto reference = readReference("ref.png", error);
//     auto result = compareImages(rendered, *reference, tolerances.pixelThreshold, error);
//     for (const std::string& failure : result->failures(tolerances)) std::cerr << failure;
//     writeImage8("ref.diff.png", differenceHeatMap(rendered, *reference, 0.1));

#include "render/image/Image.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

// A case passes when every limit holds. Defaults allow what a different GPU or driver changes
// (a few levels of rounding, a handful of edge pixels) and catch a moved shadow or object.
struct ComparisonTolerances {
    double maxRmse = 0.01;          // root mean square difference, 0..1
    double minPsnr = 0.0;           // dB; 0: not checked
    double pixelThreshold = 0.1;    // a pixel differs when a channel differs by more than this
    double maxOverThreshold = 0.01; // share of pixels that may differ, 0..1
    double maxDifference = 1.0;     // the largest channel difference, 0..1; 1: not checked
};

// Differences are in the images' own units: 0..1 per 8-bit level / 255, the float value for
// linear float images.
struct ImageComparison {
    double rmse = 0.0;
    double psnr = 0.0; // dB; infinite for identical images
    double meanDifference = 0.0;
    double maxDifference = 0.0;
    int maxX = 0, maxY = 0; // where the largest difference is
    size_t pixelsOverThreshold = 0;
    size_t pixelCount = 0;

    // maxDifference in 8-bit levels (0..255), for 8-bit comparisons.
    int maxLevels() const { return int(std::lround(maxDifference * 255.0)); }
    double overThresholdShare() const {
        return pixelCount ? double(pixelsOverThreshold) / double(pixelCount) : 0.0;
    }
    // One line per exceeded tolerance ("RMSE 0.0312 > 0.01"); empty when the case passes.
    std::vector<std::string> failures(const ComparisonTolerances& tolerances) const;
    std::string summary() const; // "RMSE 0.0012, PSNR 58.4 dB, max 0.031 at (12, 40), 0.00% > 0.1"
};

// readImage8 (render/image/ImageIo.h) for a scene test's reference: nullopt and a message naming
// the file when it cannot be read ("<file>: cannot read the reference image: ...") or does not
// exist (which says how to create it).
[[nodiscard]] std::optional<RgbaImage8> readReference(const std::filesystem::path& file,
                                                      std::string& error);

// nullopt when the sizes differ (error says both sizes). A pixel counts in
// pixelsOverThreshold when one of its R, G, B channels differs by more than pixelThreshold
// (0: any difference at all).
[[nodiscard]] std::optional<ImageComparison> compareImages(const RgbaImage8& rendered,
                                                           const RgbaImage8& reference,
                                                           double pixelThreshold,
                                                           std::string& error);
// The same for linear float images (HDR colour, velocity), differences in their values.
[[nodiscard]] std::optional<ImageComparison> compareImages(const RgbaImageF& rendered,
                                                           const RgbaImageF& reference,
                                                           double pixelThreshold,
                                                           std::string& error);

// The reference dimmed to a quarter of its grey value, with differing pixels coloured by how
// much they differ: blue (small) over cyan and green to yellow as the difference approaches
// `threshold`, red at or above it.
RgbaImage8 differenceHeatMap(const RgbaImage8& rendered, const RgbaImage8& reference,
                             double threshold);

} // namespace penumbra
