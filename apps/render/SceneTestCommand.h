#pragma once
// penumbra-render --compare REFERENCE and --suite FILE: scene tests for users' CI
// (docs/scene-tests.md). Both render through SequenceRenderer, so a case's frame is the same
// image a --path run writes at that time.

#include "SequenceRenderer.h"

#include "render/sequence/ImageComparison.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace penumbra {

struct SceneTestOptions {
    std::string compare;                         // reference image for the one-frame render
    std::string diff;                            // heat map file; default: <output stem>.diff.png
    std::string suite;                           // suite JSON
    std::vector<std::string> cases;              // run only these cases of the suite (by name)
    std::string junit;                           // JUnit XML report (suites)
    std::string outputDir = "scene-test-output"; // renders and heat maps of a suite
    bool update = false;                         // rewrite the references instead of comparing
    bool listCases = false;                      // print the suite's case names and exit
    std::vector<std::string> mergeJUnit;         // reports to merge into `junit`
    ComparisonTolerances tolerances;
};

void addSceneTestOptions(CLI::App& app, SceneTestOptions& options);

// Exit codes: 0 within tolerances, 1 a tolerance exceeded, 2 the test could not run (missing or
// corrupt reference, size mismatch, bad suite).
[[nodiscard]] int runCompare(SequenceRenderer& frames, double time, const std::string& output,
                             const SceneTestOptions& options);
[[nodiscard]] int runSuite(const SceneTestOptions& options, const std::string& shaderDir);
// --list-cases and --merge-junit, which need neither a scene nor a GL context: the exit code,
// or nullopt when neither was asked for.
[[nodiscard]] std::optional<int> runSuiteQuery(const SceneTestOptions& options);

} // namespace penumbra
