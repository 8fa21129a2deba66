#include "StabilityHelpers.h"

#include "ImageDifference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace penumbra::test {

Material unlitMaterial(const glm::vec3& color) {
    Material m;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.unlit = true;
    return m;
}

RenderSettings plainSettings(int width, int height) {
    RenderSettings settings;
    settings.width = width;
    settings.height = height;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    settings.defaultLight = false;
    settings.gpuTimers = false;
    settings.ambient = glm::vec3(0.0f);
    settings.keepHdr = true; // the tests read the HDR images
    return settings;
}

size_t countNonFinite(const RgbaImageF& image) {
    return size_t(std::count_if(image.pixels.begin(), image.pixels.end(),
                                [](float v) { return !std::isfinite(v); }));
}

float maxAbsDifference(const RgbaImageF& a, const RgbaImageF& b) {
    return float(imageDifference(a, b).maxDifference);
}

float maxDifferenceWithinOnePixel(const RgbaImageF& a, const RgbaImageF& b) {
    if (a.width != b.width || a.height != b.height)
        return std::numeric_limits<float>::infinity();
    float worst = 0.0f;
    for (int y = 0; y < b.height; ++y)
        for (int x = 0; x < b.width; ++x)
            for (int c = 0; c < 3; ++c) {
                float low = std::numeric_limits<float>::infinity(), high = -low;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int ax = x + dx, ay = y + dy;
                        if (ax < 0 || ay < 0 || ax >= a.width || ay >= a.height)
                            continue;
                        low = std::min(low, a.at(ax, ay)[c]);
                        high = std::max(high, a.at(ax, ay)[c]);
                    }
                const float v = b.at(x, y)[c];
                worst = std::max({worst, low - v, v - high});
            }
    return worst;
}

float maxChannel(const RgbaImageF& image, int c) {
    float best = -std::numeric_limits<float>::infinity();
    for (size_t i = size_t(c); i < image.pixels.size(); i += 4)
        best = std::max(best, image.pixels[i]);
    return best;
}

} // namespace penumbra::test
