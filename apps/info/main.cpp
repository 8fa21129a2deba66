// penumbra-info: loads a glTF scene and prints what it holds (the project's first main job).

#include "scenegraph/DataFolders.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/SceneSummary.h"

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"Print a summary of a glTF 2.0 scene: nodes, triangles, materials, lights, "
                 "cameras, animations and bounds."};
    std::string scenePath = penumbra::bundledScene(PENUMBRA_DEFAULT_SCENE).string();
    bool decodeImages = false;
    double time = 0.0;
    app.add_option("scene", scenePath, "a .gltf or .glb file (default: the bundled demo scene)");
    app.add_flag("--decode-images", decodeImages, "decode every image (slower; checks them)");
    app.add_option("--time", time, "evaluate the animations at this time (seconds)");
    app.set_version_flag("--version", std::string("penumbra-info ") + PENUMBRA_VERSION +
                                          "\nbundled scene: " + scenePath + "\n");
    if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
        return *exitCode;

    penumbra::LoadReport report;
    penumbra::LoadOptions options;
    options.decodeImages = decodeImages;
    auto scene = penumbra::loadGltf(scenePath, report, options);
    for (const auto& w : report.warnings)
        std::cerr << "warning: " << w << "\n";
    if (!scene) {
        std::cerr << "error: " << report.error << "\n";
        return 1;
    }
    scene->update(time);
    std::cout << scenePath << "\n" << penumbra::describe(*scene);
    return 0;
}
