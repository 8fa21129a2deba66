#pragma once
// How two images a test rendered differ, measured by render/sequence/ImageComparison (R, G and
// B; alpha is opaque in every rendered image): the test fails when their sizes differ. With
// the default threshold 0, pixelsOverThreshold counts every pixel that differs at all.

#include "render/sequence/ImageComparison.h"

#include <doctest/doctest.h>

#include <optional>
#include <string>

namespace penumbra::test {

template <typename Image>
ImageComparison imageDifference(const Image& a, const Image& b, double pixelThreshold = 0.0) {
    std::string error;
    const std::optional<ImageComparison> comparison = compareImages(a, b, pixelThreshold, error);
    REQUIRE_MESSAGE(comparison, error);
    return *comparison;
}

} // namespace penumbra::test
