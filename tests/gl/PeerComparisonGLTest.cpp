// Penumbra against committed three.js pictures (tests/data/threejs/*.png, 320x180, made by
// scripts/compare-threejs.sh --size 320x180 with three.js r187's MeshStandardMaterial on
// llvmpipe): each model is rendered with the harness's set-up (PeerScene.h) and its figures on
// the pixels the model covers must meet the product's target (PeerTargets.h: luminance and each
// channel within 0.8-1.25, SSIM >= 0.87), or miss it only where a known gap is listed, by no
// more than its measured figure. So a change of the material mapping that moves a model away
// from the glTF BRDF's look fails here without Chromium, and so does a fix that closes a gap
// without the list being updated.

#include "GlTestContext.h"
#include "PeerScene.h"
#include "PeerTargets.h"

#include "render/core/PeerComparison.h"
#include "render/image/ImageIo.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <filesystem>

using namespace penumbra;
using namespace penumbra::test;

#ifdef PENUMBRA_HAVE_SAMPLE_ASSETS
TEST_SUITE("gl") {

    TEST_CASE("peer comparison: the sample models meet the target against three.js's pictures, "
              "or their known gap") {
        requireGlContext();
        const std::filesystem::path data = std::filesystem::path(PENUMBRA_TEST_DATA) / "threejs";
        for (const PeerCase& c : peerCases()) {
            CAPTURE(c.model);
            LoadReport report;
            std::optional<Scene> scene =
                loadGltf(std::filesystem::path(PENUMBRA_SAMPLE_ASSETS) / "Models" / c.file, report);
            INFO(report.error);
            REQUIRE(scene);
            scene->setPlayingAnimations({}); // the harness's rest pose
            scene->update(0.0);
            PeerStage stage = stageLikeThreeJs(*scene, 320, 180);
            scene->update(0.0);
            Renderer renderer;
            renderer.render(*scene, stage.view, stage.settings);
            const RgbaImage8 ours = renderer.readDisplay();
            std::string error;
            const auto peer = readImage8(data / (c.model + ".png"), error);
            INFO(error);
            REQUIRE(peer);
            const uint8_t background[3] = {196, 203, 212};
            const PeerFigures f = comparePeer(ours, *peer, modelMask(ours, *peer, background));
            MESSAGE(c.model << ": " << f.summary());
            CHECK(f.maskedPixels > 1000);
            for (const std::string& failure : peerTargetFailures(c.model, f, peerKnownGaps()))
                FAIL_CHECK(failure);
        }
    }
}
#endif
