#pragma once
// A scene-test suite file: cases of scene + camera (or camera path) + times + settings, each
// with a reference image and tolerances. Format: docs/scene-tests.md; example:
// assets/suites/demo_suite.json.
//
//     std::string error;
//     std::optional<SceneTestSuite> suite = loadSceneTestSuite("suite.json", error);
//     for (const SceneTestCase& c : suite->cases)
//         for (size_t i = 0; i < c.times.size(); ++i) render(c, c.times[i]), c.referenceFor(i);

#include "render/core/RenderSettings.h"
#include "render/sequence/ImageComparison.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

// Tolerances for one GL driver: a driver that draws the references bit-identically (llvmpipe,
// which made ours) can be held to 0 while other drivers keep the suite's slack.
struct RendererTolerances {
    std::string renderer;            // matched case-insensitively as a part of GL_RENDERER
    ComparisonTolerances tolerances; // the case's tolerances with this entry's fields over them
};

struct SceneTestCase {
    std::string name;
    std::filesystem::path scene;      // resolved against the suite file's folder
    int camera = 0;                   // camera node index in scene order; -1: frame the bounds
    std::filesystem::path cameraPath; // a camera path file; empty: `camera`
    std::string variant;              // KHR_materials_variants name; empty: the file's materials
    std::vector<double> times{0.0};   // seconds; each is one comparison
    std::string animation = "all";    // which clips play (scenegraph/AnimationSelection.h)
    double fps = 30.0;                // the previous frame for motion blur is 1/fps earlier
    RenderSettings settings;
    std::filesystem::path reference; // one time: this file; several: name_<index>.ext
    ComparisonTolerances tolerances;
    std::vector<RendererTolerances> rendererTolerances; // the first that matches wins

    // The tolerances for the GL renderer string `renderer` ("llvmpipe (LLVM 15.0.6, 256 bits)"):
    // the first rendererTolerances entry it contains, else nullptr (then `tolerances` apply).
    const RendererTolerances* tolerancesFor(const std::string& renderer) const;

    std::filesystem::path referenceFor(size_t timeIndex) const;
    std::string frameName(size_t timeIndex) const; // "t=1.5"
    std::string fileStem(size_t timeIndex) const;  // "name" or "name_2"
};

struct SceneTestSuite {
    std::string name;
    std::filesystem::path file;
    std::vector<SceneTestCase> cases;
};

// Errors name the file, the case index and name, and the field.
[[nodiscard]] std::optional<SceneTestSuite>
parseSceneTestSuite(const std::string& text, const std::filesystem::path& file, std::string& error);
[[nodiscard]] std::optional<SceneTestSuite> loadSceneTestSuite(const std::filesystem::path& file,
                                                               std::string& error);

} // namespace penumbra
