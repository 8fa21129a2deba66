// Adaptive PCF (ShadowSettings::adaptivePcf): against the full kernel it may change only
// penumbra pixels, by a measured bound. The shadow factor is read as shadowed / unshadowed
// HDR colour of a matte scene with no ambient light.

#include "GlTestContext.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;

// A plane under a box and a thin pole (narrower than grid64's 8-texel footprint, the case the
// corner test can miss), lit by one light, seen from above.
Scene makeCasterScene(bool point) {
    SceneBuilder builder;
    const MaterialId material = builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f}));
    builder.addMesh(makePlane(3.0f), material, glm::dvec3(0.0));
    builder.addMesh(makeBox({0.5f, 0.25f, 0.5f}), material, glm::dvec3(-0.8, 1.0, 0.0));
    builder.addMesh(makeBox({0.02f, 0.6f, 0.02f}), material, glm::dvec3(0.9, 0.6, 0.3));
    Light light;
    light.type = point ? LightType::Point : LightType::Directional;
    light.intensity = point ? 30.0f : 2.5f;
    builder.addLight(light, aimAlong(glm::dvec3(0.3, 3.0, 0.2), glm::dvec3(0.6, -1.0, 0.2)));
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 3.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    builder.addCamera(camera, glm::dvec3(0.0, 10.0, 0.0), glm::dvec3(0.0),
                      glm::dvec3(0.0, 0.0, -1.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    return scene;
}

// Per pixel the shadow factor (0..1), or -1 where the unshadowed pixel is black.
std::vector<float> shadowFactors(const Scene& scene, PcfMode pcf, bool adaptive) {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.ambient = glm::vec3(0.0f);
    settings.motionBlur.enabled = false;
    settings.keepHdr = true; // the factors come from the HDR image
    settings.shadows.mapSize = 256;
    settings.shadows.pcf = pcf;
    settings.shadows.adaptivePcf = adaptive;
    Renderer renderer;
    const CameraView view = CameraView::fromNode(scene, scene.cameraNodes()[0]);
    renderer.render(scene, view, settings);
    const RgbaImageF shadowed = renderer.readHdr();
    settings.shadows.enabled = false;
    renderer.render(scene, view, settings);
    const RgbaImageF unshadowed = renderer.readHdr();
    std::vector<float> factors(size_t(kSize) * kSize, -1.0f);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            if (unshadowed.at(x, y)[0] > 1e-3f)
                factors[size_t(y) * kSize + x] = shadowed.at(x, y)[0] / unshadowed.at(x, y)[0];
    return factors;
}

struct Comparison {
    int pixels = 0;            // lit by the light at all
    int penumbra = 0;          // the full kernel's factor strictly between 0 and 1
    int umbraOrLitChanged = 0; // full factor 0 or 1 but the adaptive one differs
    int changed = 0;           // |adaptive - full| > 0.01
    int flipped = 0;           // |adaptive - full| > 0.5 (misclassified)
    double maxDifference = 0.0;
};

Comparison compare(const std::vector<float>& full, const std::vector<float>& adaptive) {
    Comparison c;
    for (size_t i = 0; i < full.size(); ++i) {
        if (full[i] < 0.0f)
            continue;
        ++c.pixels;
        // RGBA16F colour: a lit pixel's ratio is 1 within half-float rounding.
        const bool extreme = full[i] < 1e-3f || full[i] > 1.0f - 1e-3f;
        const double difference = std::abs(double(adaptive[i]) - full[i]);
        c.penumbra += extreme ? 0 : 1;
        c.umbraOrLitChanged += extreme && difference > 1e-3 ? 1 : 0;
        c.changed += difference > 0.01 ? 1 : 0;
        c.flipped += difference > 0.5 ? 1 : 0;
        c.maxDifference = std::max(c.maxDifference, difference);
    }
    return c;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("adaptive PCF equals the full kernel outside penumbrae and stays near it inside") {
        requireGlContext();
        for (bool point : {false, true}) {
            const Scene scene = makeCasterScene(point);
            for (PcfMode pcf : {PcfMode::Hardware2x2, PcfMode::Grid4, PcfMode::Grid16,
                                PcfMode::Grid64, PcfMode::Poisson}) {
                CAPTURE(point);
                CAPTURE(std::string(toString(pcf)));
                const Comparison c =
                    compare(shadowFactors(scene, pcf, false), shadowFactors(scene, pcf, true));
                MESSAGE((std::string(point ? "point " : "directional ") + toString(pcf))
                        << ": " << c.pixels << " lit pixels, " << c.penumbra << " penumbra, "
                        << c.changed << " changed by > 0.01, " << c.flipped << " by > 0.5, max "
                        << c.maxDifference);
                REQUIRE(c.pixels > kSize * kSize / 2);
                REQUIRE(c.penumbra > 50); // the scene has penumbrae to lose
                // Where the full kernel is fully lit or fully shadowed every tap agrees, so the
                // early-out's first taps do too and return the same value.
                CHECK(c.umbraOrLitChanged == 0);
                if (pcf == PcfMode::Hardware2x2 || pcf == PcfMode::Grid4) {
                    CHECK(c.changed == 0); // nothing to skip: the same lookups
                } else {
                    // Measured (256 map, 128 px, directional and point light): up to 10.3% of
                    // the penumbra pixels change by more than 0.01, by at most 0.36 of the
                    // light (the thin pole's shadow inside grid64's footprint); none by 0.5.
                    CHECK(c.changed * 8 <= c.penumbra);
                    CHECK(c.maxDifference < 0.4);
                    CHECK(c.flipped == 0);
                    // The early-out is really taken: the pole's shadow sits inside grid64's
                    // and Poisson's footprints (measured 12-48 pixels change).
                    if (pcf == PcfMode::Grid64 || pcf == PcfMode::Poisson)
                        CHECK(c.changed > 5);
                }
            }
        }
    }

} // TEST_SUITE
