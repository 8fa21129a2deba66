#include "render/sequence/ImageComparison.h"

#include "render/image/ImageIo.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace penumbra {

namespace {

OIIO::ImageBuf wrap(const RgbaImage8& image) {
    const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
    return OIIO::ImageBuf(spec, const_cast<uint8_t*>(image.pixels.data()));
}

OIIO::ImageBuf wrap(const RgbaImageF& image) {
    const OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
    return OIIO::ImageBuf(spec, const_cast<float*>(image.pixels.data()));
}

template <typename Image>
std::optional<ImageComparison> compareRgb(const Image& rendered, const Image& reference,
                                          double pixelThreshold, std::string& error) {
    if (rendered.width != reference.width || rendered.height != reference.height) {
        error = "the render is " + std::to_string(rendered.width) + "x" +
                std::to_string(rendered.height) + " but the reference is " +
                std::to_string(reference.width) + "x" + std::to_string(reference.height);
        return std::nullopt;
    }
    const OIIO::ImageBuf a = wrap(rendered), b = wrap(reference);
    OIIO::ROI rgb = a.roi();
    rgb.chbegin = 0;
    rgb.chend = 3; // alpha is always opaque in the display image; leave it out of the metrics
    const OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(a, b, float(pixelThreshold), float(pixelThreshold), rgb, 1);
    // OpenImageIO 2.4 also raises `error` when pixels exceed the fail threshold; only an error
    // without failing pixels is a real one (the sizes and formats were checked above).
    if (r.error && r.nfail == 0) {
        error = "ImageBufAlgo::compare failed: " + OIIO::geterror();
        return std::nullopt;
    }
    ImageComparison result;
    result.rmse = r.rms_error;
    result.psnr = r.rms_error > 0.0 ? r.PSNR : std::numeric_limits<double>::infinity();
    result.meanDifference = r.meanerror;
    result.maxDifference = r.maxerror;
    result.maxX = r.maxx;
    result.maxY = r.maxy;
    result.pixelsOverThreshold = size_t(r.nfail);
    result.pixelCount = size_t(rendered.width) * rendered.height;
    return result;
}

std::string format(const char* pattern, double a, double b) {
    char text[128];
    std::snprintf(text, sizeof text, pattern, a, b);
    return text;
}

} // namespace

std::vector<std::string> ImageComparison::failures(const ComparisonTolerances& t) const {
    std::vector<std::string> out;
    if (rmse > t.maxRmse)
        out.push_back(format("RMSE %.5f > %.5f", rmse, t.maxRmse));
    if (t.minPsnr > 0.0 && psnr < t.minPsnr)
        out.push_back(format("PSNR %.2f dB < %.2f dB", psnr, t.minPsnr));
    if (overThresholdShare() > t.maxOverThreshold)
        out.push_back(format("%.3f%% of the pixels differ by more than the threshold, > %.3f%%",
                             100.0 * overThresholdShare(), 100.0 * t.maxOverThreshold));
    if (t.maxDifference < 1.0 && maxDifference > t.maxDifference)
        out.push_back(format("max difference %.4f > %.4f", maxDifference, t.maxDifference));
    return out;
}

std::string ImageComparison::summary() const {
    char text[256];
    std::snprintf(text, sizeof text,
                  "RMSE %.5f, PSNR %.2f dB, max difference %.4f at (%d, %d), %.3f%% of pixels "
                  "over the threshold",
                  rmse, psnr, maxDifference, maxX, maxY, 100.0 * overThresholdShare());
    return text;
}

std::optional<RgbaImage8> readReference(const std::filesystem::path& file, std::string& error) {
    if (!std::filesystem::is_regular_file(file)) {
        error = file.string() + ": reference image not found (run with --update to create it)";
        return std::nullopt;
    }
    return readImage8(file, error, "the reference image");
}

std::optional<ImageComparison> compareImages(const RgbaImage8& rendered,
                                             const RgbaImage8& reference, double pixelThreshold,
                                             std::string& error) {
    return compareRgb(rendered, reference, pixelThreshold, error);
}

std::optional<ImageComparison> compareImages(const RgbaImageF& rendered,
                                             const RgbaImageF& reference, double pixelThreshold,
                                             std::string& error) {
    return compareRgb(rendered, reference, pixelThreshold, error);
}

RgbaImage8 differenceHeatMap(const RgbaImage8& rendered, const RgbaImage8& reference,
                             double threshold) {
    RgbaImage8 map;
    map.width = reference.width;
    map.height = reference.height;
    map.pixels.resize(reference.pixels.size());
    const size_t n = std::min(rendered.pixels.size(), reference.pixels.size());
    for (size_t i = 0; i + 3 < reference.pixels.size(); i += 4) {
        const uint8_t* ref = &reference.pixels[i];
        uint8_t* out = &map.pixels[i];
        double difference = 0.0;
        if (i + 3 < n)
            for (int c = 0; c < 3; ++c)
                difference =
                    std::max(difference, std::abs(double(rendered.pixels[i + c]) - ref[c]) / 255.0);
        const uint8_t grey = uint8_t((ref[0] * 54 + ref[1] * 183 + ref[2] * 19) / 256 / 4);
        double r = grey, g = grey, b = grey;
        if (difference > 0.0) {
            const double t = std::min(difference / std::max(threshold, 1e-6), 1.0);
            if (t >= 1.0) {
                r = 255, g = 0, b = 0;
            } else {
                // blue -> cyan -> green -> yellow in three equal steps
                const double s = t * 3.0;
                if (s < 1.0)
                    r = 0, g = 255 * s, b = 255;
                else if (s < 2.0)
                    r = 0, g = 255, b = 255 * (2.0 - s);
                else
                    r = 255 * (s - 2.0), g = 255, b = 0;
            }
        }
        out[0] = uint8_t(r), out[1] = uint8_t(g), out[2] = uint8_t(b), out[3] = 255;
    }
    return map;
}

} // namespace penumbra
