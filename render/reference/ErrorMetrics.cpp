#include "render/reference/ErrorMetrics.h"

#include "render/core/ToneMap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace penumbra {

ShadowAgreement compareShadows(const RgbaImageF& factors, const ShadowReference& reference,
                               int light) {
    if (factors.width != reference.width || factors.height != reference.height)
        throw std::invalid_argument(
            "compareShadows(): shadow factors are " + std::to_string(factors.width) + "x" +
            std::to_string(factors.height) + ", the reference " + std::to_string(reference.width) +
            "x" + std::to_string(reference.height));
    ShadowAgreement result;
    double squares = 0.0;
    if (light < -1 || light > 3 || (light >= 0 && size_t(light) >= reference.lightCount))
        throw std::invalid_argument("compareShadows(): light " + std::to_string(light) + " with " +
                                    std::to_string(reference.lightCount) +
                                    " lights in the reference (-1 or 0..3)");
    const size_t first = light < 0 ? 0 : size_t(light);
    const size_t end = light < 0 ? std::min(reference.lightCount, size_t(4)) : first + 1;
    for (size_t l = first; l < end; ++l) {
        for (int y = 0; y < reference.height; ++y) {
            for (int x = 0; x < reference.width; ++x) {
                const float factor = factors.at(x, y)[l];
                const float visible = reference.visibilityAt(l, x, y);
                const bool rendererHit = factor >= 0.0f, referenceHit = visible >= 0.0f;
                if (rendererHit != referenceHit) {
                    ++result.coverageMismatches;
                    continue;
                }
                if (!referenceHit || !(reference.nDotLAt(l, x, y) > 0.0f))
                    continue;
                ++result.comparedPixels;
                if ((factor < 0.5f) != (visible < 0.5f))
                    ++result.misclassifiedPixels;
                const double d = double(factor) - double(visible);
                squares += d * d;
            }
        }
    }
    if (result.comparedPixels > 0) {
        result.misclassifiedPercent =
            100.0 * double(result.misclassifiedPixels) / double(result.comparedPixels);
        result.rmse = std::sqrt(squares / double(result.comparedPixels));
    }
    return result;
}

glm::vec3 displayEncode(glm::vec3 c, float exposure, ToneMapping toneMapping) {
    c = toneMap(glm::max(c, glm::vec3(0.0f)) * exposure, toneMapping);
    c = glm::clamp(c, 0.0f, 1.0f);
    glm::vec3 out;
    for (int i = 0; i < 3; ++i)
        out[i] = c[i] < 0.0031308f ? c[i] * 12.92f : 1.055f * std::pow(c[i], 1.0f / 2.4f) - 0.055f;
    return glm::clamp(out, 0.0f, 1.0f);
}

RgbaImage8 displayImage(const RgbaImageF& linear, float exposure, ToneMapping toneMapping) {
    RgbaImage8 display;
    display.width = linear.width;
    display.height = linear.height;
    display.pixels.reserve(linear.pixels.size());
    for (size_t i = 0; i + 3 < linear.pixels.size(); i += 4) {
        const glm::vec3 c = displayEncode(
            {linear.pixels[i], linear.pixels[i + 1], linear.pixels[i + 2]}, exposure, toneMapping);
        for (int k = 0; k < 3; ++k)
            display.pixels.push_back(uint8_t(std::lround(c[k] * 255.0f)));
        display.pixels.push_back(255);
    }
    return display;
}

namespace {

void requireSameSize(const RgbaImageF& a, const RgbaImageF& b, const char* where) {
    if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
        throw std::invalid_argument(std::string(where) + ": image is " + std::to_string(a.width) +
                                    "x" + std::to_string(a.height) + ", the reference " +
                                    std::to_string(b.width) + "x" + std::to_string(b.height));
}

double psnrFromSquares(double squares, size_t count) {
    if (count == 0 || squares == 0.0)
        return std::numeric_limits<double>::infinity();
    return 10.0 * std::log10(1.0 / (squares / double(count)));
}

} // namespace

double displayPsnr(const RgbaImageF& image, const RgbaImageF& reference, float exposure,
                   ToneMapping toneMapping) {
    requireSameSize(image, reference, "displayPsnr()");
    double squares = 0.0;
    const size_t pixels = size_t(image.width) * size_t(image.height);
    for (size_t i = 0; i < pixels; ++i) {
        const float* a = &image.pixels[i * 4];
        const float* b = &reference.pixels[i * 4];
        const glm::vec3 d = displayEncode({a[0], a[1], a[2]}, exposure, toneMapping) -
                            displayEncode({b[0], b[1], b[2]}, exposure, toneMapping);
        squares += double(d.x) * d.x + double(d.y) * d.y + double(d.z) * d.z;
    }
    return psnrFromSquares(squares, pixels * 3);
}

double linearPsnr(const RgbaImageF& image, const RgbaImageF& reference, float exposure) {
    requireSameSize(image, reference, "linearPsnr()");
    double squares = 0.0;
    const size_t pixels = size_t(image.width) * size_t(image.height);
    for (size_t i = 0; i < pixels; ++i) {
        for (int c = 0; c < 3; ++c) {
            const double d = double(std::clamp(image.pixels[i * 4 + c] * exposure, 0.0f, 1.0f)) -
                             double(std::clamp(reference.pixels[i * 4 + c] * exposure, 0.0f, 1.0f));
            squares += d * d;
        }
    }
    return psnrFromSquares(squares, pixels * 3);
}

RgbaImage8 displayErrorImage(const RgbaImageF& image, const RgbaImageF& reference, float exposure,
                             ToneMapping toneMapping, float gain) {
    requireSameSize(image, reference, "displayErrorImage()");
    RgbaImage8 out;
    out.width = image.width;
    out.height = image.height;
    const size_t pixels = size_t(image.width) * size_t(image.height);
    out.pixels.resize(pixels * 4);
    for (size_t i = 0; i < pixels; ++i) {
        const float* a = &image.pixels[i * 4];
        const float* b = &reference.pixels[i * 4];
        const glm::vec3 d = displayEncode({a[0], a[1], a[2]}, exposure, toneMapping) -
                            displayEncode({b[0], b[1], b[2]}, exposure, toneMapping);
        const float rms = std::sqrt(glm::dot(d, d) / 3.0f);
        const auto grey = uint8_t(std::lround(std::clamp(rms * gain, 0.0f, 1.0f) * 255.0f));
        out.pixels[i * 4 + 0] = out.pixels[i * 4 + 1] = out.pixels[i * 4 + 2] = grey;
        out.pixels[i * 4 + 3] = 255;
    }
    return out;
}

} // namespace penumbra
