// The error metrics against values worked out by hand.

#include "render/reference/ErrorMetrics.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace penumbra;

namespace {

RgbaImageF uniformImage(int w, int h, glm::vec4 value) {
    RgbaImageF image;
    image.width = w;
    image.height = h;
    for (int i = 0; i < w * h; ++i)
        image.pixels.insert(image.pixels.end(), {value.r, value.g, value.b, value.a});
    return image;
}

ShadowReference reference2x2(std::initializer_list<float> visibility,
                             std::initializer_list<float> nDotL) {
    ShadowReference ref;
    ref.width = 2;
    ref.height = 2;
    ref.lightCount = 1;
    ref.visibility = visibility;
    ref.nDotL = nDotL;
    return ref;
}

} // namespace

TEST_CASE("compareShadows counts misclassified pixels among lit-facing pixels with geometry") {
    // Pixels: (0,0) lit both; (1,0) renderer 0.2 vs reference lit -> misclassified, error 0.8;
    // (0,1) facing away (N.L < 0): not compared; (1,1) no geometry in the renderer only.
    const ShadowReference ref = reference2x2({1.0f, 1.0f, 0.0f, 0.0f}, {0.5f, 0.5f, -0.3f, 0.9f});
    RgbaImageF factors = uniformImage(2, 2, glm::vec4(-1.0f));
    factors.pixels[0] = 1.0f;
    factors.pixels[4] = 0.2f;
    factors.pixels[8] = 1.0f;
    factors.pixels[12] = -1.0f;
    const ShadowAgreement a = compareShadows(factors, ref);
    CHECK(a.comparedPixels == 2);
    CHECK(a.misclassifiedPixels == 1);
    CHECK(a.misclassifiedPercent == doctest::Approx(50.0));
    CHECK(a.rmse == doctest::Approx(std::sqrt(0.8 * 0.8 / 2.0)));
    CHECK(a.coverageMismatches == 1);

    CHECK_THROWS_WITH_AS(compareShadows(uniformImage(3, 2, glm::vec4(1.0f)), ref),
                         "compareShadows(): shadow factors are 3x2, the reference 2x2",
                         std::invalid_argument);
}

TEST_CASE("displayEncode follows the sRGB transfer function and the tone maps") {
    CHECK(displayEncode(glm::vec3(0.0f), 1.0f, ToneMapping::Clamp).x == 0.0f);
    CHECK(displayEncode(glm::vec3(1.0f), 1.0f, ToneMapping::Clamp).x == doctest::Approx(1.0f));
    CHECK(displayEncode(glm::vec3(5.0f), 1.0f, ToneMapping::Clamp).x == doctest::Approx(1.0f));
    // 0.002 is on the linear segment: 12.92 * 0.002.
    CHECK(displayEncode(glm::vec3(0.002f), 1.0f, ToneMapping::Clamp).x ==
          doctest::Approx(0.02584f));
    // 0.5 linear is 0.7354 in sRGB; exposure 0.5 on 1.0 gives the same.
    CHECK(displayEncode(glm::vec3(1.0f), 0.5f, ToneMapping::Clamp).x ==
          doctest::Approx(0.735357f).epsilon(1e-4));
    // Reinhard: 1 -> 0.5.
    CHECK(displayEncode(glm::vec3(1.0f), 1.0f, ToneMapping::Reinhard).x ==
          doctest::Approx(0.735357f).epsilon(1e-4));
}

TEST_CASE("PSNR is 10 log10(1 / MSE) on display values and infinite for equal images") {
    const RgbaImageF a = uniformImage(4, 4, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    CHECK(displayPsnr(a, a, 1.0f, ToneMapping::Clamp) == std::numeric_limits<double>::infinity());
    // Black against white: MSE 1 on every channel -> 0 dB.
    const RgbaImageF black = uniformImage(4, 4, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const RgbaImageF white = uniformImage(4, 4, glm::vec4(1.0f));
    CHECK(displayPsnr(black, white, 1.0f, ToneMapping::Clamp) == doctest::Approx(0.0));
    // One channel of one pixel in 16 off by 0.1 in linear HDR clamped: MSE 0.01 / 48.
    RgbaImageF b = a;
    b.pixels[0] = 0.6f;
    CHECK(linearPsnr(b, a) == doctest::Approx(10.0 * std::log10(48.0 / 0.01)).epsilon(1e-4));
    // The display PSNR of the same difference uses the sRGB-encoded values.
    const double d = double(displayEncode(glm::vec3(0.6f), 1.0f, ToneMapping::Clamp).x -
                            displayEncode(glm::vec3(0.5f), 1.0f, ToneMapping::Clamp).x);
    CHECK(displayPsnr(b, a, 1.0f, ToneMapping::Clamp) ==
          doctest::Approx(10.0 * std::log10(48.0 / (d * d))).epsilon(1e-4));
    CHECK_THROWS_AS(displayPsnr(a, uniformImage(2, 2, glm::vec4(0.0f)), 1.0f, ToneMapping::Clamp),
                    std::invalid_argument);
}

TEST_CASE("displayErrorImage shows each pixel's RMS display error times the gain as grey") {
    const RgbaImageF a = uniformImage(2, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    RgbaImageF b = a;
    b.pixels[0] = 0.6f; // pixel 0, red only
    const double d = double(displayEncode(glm::vec3(0.6f), 1.0f, ToneMapping::Clamp).x -
                            displayEncode(glm::vec3(0.5f), 1.0f, ToneMapping::Clamp).x);
    const RgbaImage8 error = displayErrorImage(b, a, 1.0f, ToneMapping::Clamp, 4.0f);
    REQUIRE(error.width == 2);
    REQUIRE(error.height == 1);
    // One channel of three off by d: RMS d / sqrt(3), times 4, of 255.
    const int expected = int(std::lround(4.0 * d / std::sqrt(3.0) * 255.0));
    CHECK(expected > 30); // the difference is visible, not rounded away
    CHECK(int(error.at(0, 0)[0]) == expected);
    CHECK(int(error.at(0, 0)[1]) == expected);
    CHECK(int(error.at(0, 0)[2]) == expected);
    CHECK(int(error.at(0, 0)[3]) == 255);
    CHECK(int(error.at(1, 0)[0]) == 0); // equal pixels: black
    // Black against white saturates at any gain >= 1.
    const RgbaImageF black = uniformImage(1, 1, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    const RgbaImageF white = uniformImage(1, 1, glm::vec4(1.0f));
    CHECK(int(displayErrorImage(black, white, 1.0f, ToneMapping::Clamp, 1.0f).at(0, 0)[0]) == 255);
    CHECK_THROWS_AS(
        displayErrorImage(a, uniformImage(1, 1, glm::vec4(0.0f)), 1.0f, ToneMapping::Clamp, 4.0f),
        std::invalid_argument);
}

TEST_CASE("displayImage rounds each pixel's display value to 8 bits, alpha 255") {
    RgbaImageF linear;
    linear.width = 2;
    linear.height = 1;
    // 0.5 linear is 0.73535 in sRGB: 187.5 of 255, rounded up; 0.002 is 0.02584: 6.6 -> 7.
    linear.pixels = {5.0f, 0.0f, 0.5f, 0.25f, 0.002f, 1.0f, -1.0f, 1.0f};
    const RgbaImage8 display = displayImage(linear, 1.0f, ToneMapping::Clamp);
    CHECK(display.width == 2);
    CHECK(display.height == 1);
    CHECK(display.pixels == std::vector<uint8_t>{255, 0, 188, 255, 7, 255, 0, 255});
}
