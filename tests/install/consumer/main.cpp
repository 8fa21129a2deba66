// Renders one headless frame of the scene given on the command line with an installed Penumbra.
#include "render/Renderer.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlLoader.h"
#include "scenegraph/GltfLoader.h"

#include <iostream>

int main(int argc, char** argv) {
    std::string error;
    auto context = penumbra::EglContext::tryCreate({}, error);
    if (argc < 2 || !context || !(error = penumbra::loadGlFunctions()).empty())
        return std::cerr << "consumer: " << (argc < 2 ? "usage: consumer SCENE" : error) << "\n", 1;
    penumbra::LoadReport report;
    std::optional<penumbra::Scene> scene = penumbra::loadGltf(argv[1], report);
    if (!scene)
        return std::cerr << "consumer: " << report.error << "\n", 1;
    scene->update(0.0);
    penumbra::RenderSettings settings;
    settings.width = 64;
    settings.height = 36;
    penumbra::Renderer renderer(SHADERS);
    const auto stats =
        renderer.render(*scene, penumbra::CameraView::framing(*scene, 64.0 / 36.0), settings);
    const penumbra::RgbaImage8 image = renderer.readDisplay();
    std::cout << "consumer: " << stats.drawCount << " draws, " << image.width << "x" << image.height
              << " image\n";
    return 0;
}
