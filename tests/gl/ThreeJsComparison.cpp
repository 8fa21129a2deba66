#include "ThreeJsComparison.h"

#include "PeerScene.h"

#include "render/image/ImageIo.h"

#include "scenegraph/GltfLoader.h"

#include <filesystem>

namespace penumbra::test {

std::optional<PeerFigures> compareWithThreeJs(const PeerCase& c, std::string& error) {
    LoadReport report;
    std::optional<Scene> scene =
        loadGltf(std::filesystem::path(PENUMBRA_SAMPLE_ASSETS) / "Models" / c.file, report);
    if (!scene) {
        error = report.error;
        return std::nullopt;
    }
    PeerStage stage = stageLikeThreeJs(*scene, 320, 180);
    scene->update(0.0);
    Renderer renderer;
    renderer.render(*scene, stage.view, stage.settings);
    const RgbaImage8 ours = renderer.readDisplay();
    const auto peer = readImage8(
        std::filesystem::path(PENUMBRA_TEST_DATA) / "threejs" / (c.model + ".png"), error);
    if (!peer)
        return std::nullopt;
    const uint8_t background[3] = {196, 203, 212}; // the harness's, 8-bit sRGB
    return comparePeer(ours, *peer, modelMask(ours, *peer, background));
}

} // namespace penumbra::test
