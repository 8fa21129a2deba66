// Render every model many times in one context, releasing its GPU scene after each frame: the
// driver's count of live GL objects must not grow, and destroying the renderer must bring it
// back to an empty context.

#include "GlObjectCensus.h"
#include "RobustnessContext.h"

#include "render/Renderer.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> models() {
    std::vector<fs::path> files = {PENUMBRA_DEFAULT_SCENE,
                                   fs::path(PENUMBRA_TEST_DATA_DIR) / "triangle.gltf",
                                   fs::path(PENUMBRA_TEST_DATA_DIR) / "quantized_interleaved.gltf"};
    const char* env = std::getenv("PENUMBRA_SAMPLE_ASSETS");
    const fs::path samples = env && *env ? fs::path(env) : fs::path(PENUMBRA_SAMPLE_ASSETS);
    if (!samples.empty()) {
        REQUIRE_MESSAGE(fs::is_directory(samples / "Models"), samples.string());
        for (const auto& model : fs::directory_iterator(samples / "Models"))
            for (const auto& variant : fs::directory_iterator(model.path()))
                if (variant.is_directory())
                    for (const auto& file : fs::directory_iterator(variant.path()))
                        if (file.path().extension() == ".gltf" || file.path().extension() == ".glb")
                            files.push_back(file.path());
    }
    std::sort(files.begin() + 3, files.end());
    return files;
}

// A leak shows as a difference between the census after cycle 1 and after the last, so any
// count from 2 catches one that happens every cycle; 10 also catches one every few cycles (a
// pool that grows in steps) and costs a fifth of the 50 this ran before (122 s of CI here).
int cycles() {
    const char* env = std::getenv("PENUMBRA_ACCOUNTING_CYCLES");
    return env && *env ? std::max(2, std::atoi(env)) : 10;
}

} // namespace

TEST_CASE("GL objects: every model rendered and released many times leaves no object behind") {
    auto context = test::makeRobustnessContext();
    const test::GlObjectCensus empty = test::takeGlCensus();
    REQUIRE_MESSAGE(empty.total() == 0, empty.describe());
    const int n = cycles();
    size_t rendered = 0;
    {
        Renderer renderer(PENUMBRA_SHADER_DIR);
        RenderSettings settings;
        settings.width = 48;
        settings.height = 27;
        settings.shadows.mapSize = 128;
        for (const fs::path& file : models()) {
            CAPTURE(file.string());
            LoadReport report;
            auto scene = loadGltf(file, report);
            if (!scene) {
                // Only files that require an unsupported extension may be refused.
                CHECK_MESSAGE(report.error.find("requires extension") != std::string::npos,
                              report.error);
                continue;
            }
            scene->update(0.0);
            scene->update(1.0 / 30.0);
            const CameraView view = CameraView::framing(*scene, 48.0 / 27.0);
            test::GlObjectCensus afterFirst;
            for (int cycle = 0; cycle < n; ++cycle) {
                renderer.render(*scene, view, settings);
                renderer.forgetScene();
                if (cycle == 0) {
                    afterFirst = test::takeGlCensus();
                } else if (cycle == n - 1) {
                    const test::GlObjectCensus last = test::takeGlCensus();
                    CHECK_MESSAGE(last == afterFirst, "after cycle 1: ", afterFirst.describe(),
                                  "; after cycle ", n, ": ", last.describe());
                }
            }
            ++rendered;
        }
    }
    const test::GlObjectCensus end = test::takeGlCensus();
    CHECK_MESSAGE(end == empty, "after the renderer is gone: ", end.describe());
    MESSAGE(rendered << " models x " << n << " cycles");
    CHECK(rendered >= 3);
}
