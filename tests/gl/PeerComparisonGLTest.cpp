// Penumbra against committed three.js pictures (tests/data/threejs/*.png, 320x180, made by
// scripts/compare-threejs.sh --size 320x180 with three.js r187's MeshStandardMaterial on
// llvmpipe): each model is rendered with the harness's set-up (PeerScene.h) and its figures on
// the pixels the model covers must meet the product's target (PeerTargets.h: luminance and each
// channel within 0.8-1.25, SSIM >= 0.87), or miss it only where a known gap is listed, by no
// more than its measured figure. So a change of the material mapping that moves a model away
// from the glTF BRDF's look fails here without Chromium, and so does a fix that closes a gap
// without the list being updated. Built only with PENUMBRA_SAMPLE_ASSETS (tests/gl/CMakeLists.txt).

#include "GlTestContext.h"
#include "PeerTargets.h"
#include "ThreeJsComparison.h"

#include <doctest/doctest.h>

using namespace penumbra;
using namespace penumbra::test;

TEST_SUITE("gl") {

    TEST_CASE("peer comparison: the sample models meet the target against three.js's pictures, "
              "or their known gap") {
        requireGlContext();
        for (const PeerCase& c : peerCases()) {
            CAPTURE(c.model);
            std::string error;
            const std::optional<PeerFigures> figures = compareWithThreeJs(c, error);
            INFO(error);
            REQUIRE(figures);
            const PeerFigures& f = *figures;
            MESSAGE(c.model << ": " << f.summary());
            CHECK(f.maskedPixels > 1000);
            for (const std::string& failure : peerTargetFailures(c.model, f, peerKnownGaps()))
                FAIL_CHECK(failure);
        }
    }
}
