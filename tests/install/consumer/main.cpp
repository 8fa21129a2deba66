// Renders one headless frame of the scene given on the command line with an installed Penumbra,
// writes it to the image file given second and reads it back (render_image).
#include "render/Renderer.h"
#include "render/image/ImageIo.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlLoader.h"
#include "scenegraph/GltfLoader.h"

#include <iostream>

int main(int argc, char** argv) {
    std::string error;
    auto context = penumbra::EglContext::tryCreate({}, error);
    if (argc < 3 || !context || !(error = penumbra::loadGlFunctions()).empty())
        return std::cerr << "consumer: " << (argc < 3 ? "usage: consumer SCENE IMAGE" : error)
                         << "\n",
               1;
    penumbra::LoadReport report;
    std::optional<penumbra::Scene> scene = penumbra::loadGltf(argv[1], report);
    if (!scene)
        return std::cerr << "consumer: " << report.error << "\n", 1;
    scene->update(0.0);
    penumbra::RenderSettings settings;
    settings.width = 64;
    settings.height = 36;
    penumbra::Renderer renderer(SHADERS);
    penumbra::GpuSceneHandle gpuScene = renderer.upload(*scene);
    const auto stats =
        renderer.render(gpuScene, penumbra::CameraView::framing(*scene, 64.0 / 36.0), settings);
    const penumbra::RgbaImage8 image = renderer.readDisplay();
    if (std::string writeError = penumbra::writeImage8(argv[2], image); !writeError.empty())
        return std::cerr << "consumer: " << writeError << "\n", 1;
    const std::optional<penumbra::RgbaImage8> back = penumbra::readImage8(argv[2], error);
    if (!back || back->pixels != image.pixels)
        return std::cerr << "consumer: " << (back ? "the image read back differs" : error) << "\n",
               1;
    std::cout << "consumer: " << stats.drawCount << " draws, " << image.width << "x" << image.height
              << " image, read back from " << argv[2] << "\n";
    return 0;
}
