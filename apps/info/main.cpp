// penumbra-info: loads a glTF scene and prints what it holds (the project's first main job).
// Several files in one run (each summary starts with its path line, each failure is an
// "error: FILE: ..." line) load without paying the program's start-up once per file, which is
// what the publishing suite's validator test does with hundreds of files.

#include "scenegraph/DataFolders.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/SceneSummary.h"

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    CLI::App app{"Print a summary of a glTF 2.0 scene: nodes, triangles, materials, lights, "
                 "cameras, animations and bounds."};
    const std::string bundled = penumbra::bundledScene(PENUMBRA_DEFAULT_SCENE).string();
    std::vector<std::string> scenePaths;
    bool decodeImages = false;
    double time = 0.0;
    app.add_option("scene", scenePaths,
                   "one or more .gltf or .glb files (default: the bundled demo scene); exit 1 "
                   "when any does not load");
    app.add_flag("--decode-images", decodeImages, "decode every image (slower; checks them)");
    app.add_option("--time", time, "evaluate the animations at this time (seconds)");
    app.set_version_flag("--version", std::string("penumbra-info ") + PENUMBRA_VERSION +
                                          "\nbundled scene: " + bundled + "\n");
    if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
        return *exitCode;

    if (scenePaths.empty())
        scenePaths.push_back(bundled);

    penumbra::LoadOptions options;
    options.decodeImages = decodeImages;
    int exitCode = 0;
    for (const std::string& scenePath : scenePaths) {
        penumbra::LoadReport report;
        auto scene = penumbra::loadGltf(scenePath, report, options);
        for (const auto& w : report.warnings)
            std::cerr << "warning: " << w << "\n";
        if (!scene) {
            std::cerr << "error: " << report.error << std::endl;
            exitCode = 1;
            continue;
        }
        scene->update(time);
        std::cout << scenePath << "\n" << penumbra::describe(*scene) << std::flush;
    }
    return exitCode;
}
