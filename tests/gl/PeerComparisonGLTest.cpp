// Penumbra against committed three.js pictures (tests/data/threejs/*.png, 320x180, made by
// scripts/compare-threejs.sh --size 320x180 with three.js r187's MeshStandardMaterial on
// llvmpipe): each model is rendered with the harness's set-up (PeerScene.h) and the figures on
// the pixels the model covers must stay inside the bounds measured when the pictures were
// made (docs/threejs-comparison.md), so a change of the material mapping that moves a model
// away from the glTF BRDF's look fails here without Chromium.

#include "GlTestContext.h"
#include "PeerScene.h"

#include "render/core/PeerComparison.h"
#include "render/image/ImageIo.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <filesystem>

using namespace penumbra;
using namespace penumbra::test;

namespace {

struct PeerCase {
    const char* model;   // tests/data/threejs/<model>.png
    const char* file;    // under PENUMBRA_SAMPLE_ASSETS/Models
    double luminance[2]; // allowed luminance ratio, ours / three.js
    double channel[2];   // allowed ratio of each channel's mean
    double minSsim;
};

// Bounds: the figures measured on this code (docs/threejs-comparison.md) with a margin of
// about 0.05 on the ratios and 0.03 on SSIM.
const PeerCase kCases[] = {
#include "PeerComparisonCases.inc"
};

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("peer comparison: the sample models stay close to three.js's PBR pictures") {
        requireGlContext();
        const std::filesystem::path data = std::filesystem::path(PENUMBRA_TEST_DATA) / "threejs";
        for (const PeerCase& c : kCases) {
            CAPTURE(std::string(c.model));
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
            const auto peer = readImage8(data / (std::string(c.model) + ".png"), error);
            INFO(error);
            REQUIRE(peer);
            const uint8_t background[3] = {196, 203, 212};
            const PeerFigures f = comparePeer(ours, *peer, modelMask(ours, *peer, background));
            MESSAGE(std::string(c.model) << ": " << f.summary());
            CHECK(f.maskedPixels > 1000);
            CHECK(f.luminanceRatio >= c.luminance[0]);
            CHECK(f.luminanceRatio <= c.luminance[1]);
            for (int ch = 0; ch < 3; ++ch) {
                CAPTURE(ch);
                CHECK(f.channelRatio[ch] >= c.channel[0]);
                CHECK(f.channelRatio[ch] <= c.channel[1]);
            }
            CHECK(f.ssim >= c.minSsim);
        }
    }
}
