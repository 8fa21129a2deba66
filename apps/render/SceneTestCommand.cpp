#include "SceneTestCommand.h"

#include "render/core/SettingsSchema.h"

#include "SequenceCommand.h"

#include "render/image/ImageIo.h"
#include "render/platform/GlLoader.h"
#include "render/sequence/JUnitReport.h"
#include "render/sequence/SceneTestSuite.h"
#include "scenegraph/AnimationSelection.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/MaterialVariants.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>

namespace penumbra {

void addSceneTestOptions(CLI::App& app, SceneTestOptions& options) {
    app.add_option("--compare", options.compare,
                   "compare the render with this reference image; exit 1 when a tolerance is "
                   "exceeded, 2 when the comparison cannot run");
    app.add_option("--diff", options.diff,
                   "difference heat map to write (default: the output's name + .diff.png)");
    app.add_option("--suite", options.suite, "run the scene-test suite in this JSON file");
    app.add_option("--case", options.cases,
                   "run only the suite case of this name (repeat for several)");
    app.add_option("--junit", options.junit, "write a JUnit XML report of the suite");
    app.add_option("--output-dir", options.outputDir, "folder for a suite's renders and heat maps")
        ->capture_default_str();
    app.add_flag("--list-cases", options.listCases,
                 "with --suite: print the case names (after --case), one a line, and exit");
    app.add_option("--merge-junit", options.mergeJUnit,
                   "render nothing: merge these JUnit reports of suite runs (e.g. a farm's "
                   "tasks) into --junit, print the summary, exit as the whole suite would; a "
                   "missing report counts as an error")
        ->expected(1, -1);
    app.add_flag("--update", options.update,
                 "rewrite the references with the new renders (after reviewing them)");
    ComparisonTolerances& t = options.tolerances;
    app.add_option("--max-rmse", t.maxRmse, "largest allowed RMSE (0..1)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--min-psnr", t.minPsnr, "smallest allowed PSNR in dB (0: not checked)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    app.add_option("--pixel-threshold", t.pixelThreshold,
                   "a pixel differs when a channel differs by more than this (0..1)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--max-over-threshold", t.maxOverThreshold,
                   "largest allowed share of differing pixels (0..1)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    app.add_option("--max-difference", t.maxDifference,
                   "largest allowed channel difference (0..1; 1: not checked)")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
}

namespace {

struct Verdict {
    SceneTestResult::Outcome outcome = SceneTestResult::Outcome::Passed;
    std::string message, details;
};

// Renders have been made; compares (or updates) one frame and writes its heat map.
Verdict judge(const RgbaImage8& rendered, const std::filesystem::path& reference,
              const std::filesystem::path& heatMap, const ComparisonTolerances& tolerances,
              bool update) {
    Verdict verdict;
    if (update) {
        if (std::string error = writeImage8(reference, rendered); !error.empty())
            return {SceneTestResult::Outcome::Error, error, ""};
        verdict.details = "updated " + reference.string();
        return verdict;
    }
    std::string error;
    std::optional<RgbaImage8> expected = readReference(reference, error);
    std::optional<ImageComparison> result;
    if (expected)
        result = compareImages(rendered, *expected, tolerances.pixelThreshold, error);
    if (!result)
        return {SceneTestResult::Outcome::Error, error, ""};
    verdict.details = result->summary();
    if (std::string writeError =
            writeImage8(heatMap, differenceHeatMap(rendered, *expected, tolerances.pixelThreshold));
        !writeError.empty())
        verdict.details += "; " + writeError;
    else
        verdict.details += "; heat map " + heatMap.string();
    const std::vector<std::string> failures = result->failures(tolerances);
    if (!failures.empty()) {
        verdict.outcome = SceneTestResult::Outcome::Failed;
        for (const std::string& failure : failures)
            verdict.message += (verdict.message.empty() ? "" : "; ") + failure;
    }
    return verdict;
}

int exitCode(SceneTestResult::Outcome outcome) {
    return outcome == SceneTestResult::Outcome::Passed   ? 0
           : outcome == SceneTestResult::Outcome::Failed ? 1
                                                         : 2;
}

} // namespace

int runCompare(SequenceRenderer& frames, double time, const std::string& output,
               const SceneTestOptions& options) {
    const RenderedFrame frame = frames.renderAt(time);
    if (std::string error = writeImage8(output, frame.display); !error.empty()) {
        std::cerr << "error: " << error << "\n";
        return 2;
    }
    std::filesystem::path heatMap = options.diff;
    if (heatMap.empty())
        heatMap = std::filesystem::path(output).replace_extension(".diff.png");
    const Verdict verdict =
        judge(frame.display, options.compare, heatMap, options.tolerances, options.update);
    const char* label = verdict.outcome == SceneTestResult::Outcome::Passed   ? "PASS"
                        : verdict.outcome == SceneTestResult::Outcome::Failed ? "FAIL"
                                                                              : "ERROR";
    std::cout << label << " " << options.compare << ": " << verdict.details << "\n";
    if (!verdict.message.empty())
        std::cerr << (verdict.outcome == SceneTestResult::Outcome::Error ? "error: " : "fail: ")
                  << verdict.message << "\n";
    return exitCode(verdict.outcome);
}

namespace {

// --case: the suite narrowed to the named cases, in the order given. Returns "" or why not (a
// name the suite lacks, with the names it has).
std::string keepOnlyCases(SceneTestSuite& suite, const std::vector<std::string>& names,
                          const std::string& suiteFile) {
    std::vector<SceneTestCase> chosen;
    for (const std::string& name : names) {
        const auto found = std::find_if(suite.cases.begin(), suite.cases.end(),
                                        [&](const SceneTestCase& c) { return c.name == name; });
        if (found == suite.cases.end()) {
            std::string known;
            for (const SceneTestCase& c : suite.cases)
                known += (known.empty() ? "" : ", ") + c.name;
            return suiteFile + ": no case named '" + name + "' (the suite has: " + known + ")";
        }
        chosen.push_back(*found);
    }
    suite.cases = std::move(chosen);
    return "";
}

// Cases often share a scene file: each is loaded and uploaded once. Null with `error` when it
// does not load.
struct CachedScene {
    std::unique_ptr<Scene> scene;
    GpuSceneHandle gpuScene; // after the scene: it refers to it
};
using SceneCache = std::map<std::string, CachedScene>;
CachedScene* cachedScene(Renderer& renderer, SceneCache& scenes, const std::filesystem::path& file,
                         std::string& error) {
    CachedScene& cached = scenes[file.string()];
    if (!cached.scene) {
        LoadReport report;
        std::optional<Scene> loaded = loadGltf(file.string(), report);
        if (!loaded) {
            error = report.error;
            return nullptr;
        }
        cached.scene = std::make_unique<Scene>(std::move(*loaded));
        cached.gpuScene = renderer.upload(*cached.scene);
    }
    return &cached;
}

// The case's camera: its camera path, else its camera node, else (-1 or a scene without
// cameras) a framing of the bounds. Nullopt with `error` when the path or the index is bad.
std::optional<CameraSource> caseCamera(const SceneTestCase& c, const Scene& scene,
                                       std::string& error) {
    const std::vector<NodeId> cameras = scene.cameraNodes();
    if (!c.cameraPath.empty())
        return pathCameraSource(c.cameraPath.string(), NodeId{}, error);
    if (c.camera < 0 || cameras.empty())
        return CameraSource::framing();
    if (size_t(c.camera) < cameras.size())
        return CameraSource::fromNode(cameras[size_t(c.camera)]);
    error = "camera " + std::to_string(c.camera) + " but the scene has " +
            std::to_string(cameras.size()) + " camera node(s)";
    return std::nullopt;
}

// One frame of a case: rendered, written to `outDir`, judged against its reference (or made
// the reference); a render or write failure is the frame's error, not the suite's end.
SceneTestResult runFrame(SequenceRenderer& frames, const SceneTestCase& c, size_t index,
                         const std::filesystem::path& outDir, bool update,
                         const std::string& glRenderer) {
    const auto start = std::chrono::steady_clock::now();
    SceneTestResult result{c.name, c.frameName(index), SceneTestResult::Outcome::Passed, "", "",
                           0.0};
    try {
        const RenderedFrame frame = frames.renderAt(c.times[index]);
        const std::filesystem::path render = outDir / (c.fileStem(index) + ".png");
        if (std::string writeError = writeImage8(render, frame.display); !writeError.empty())
            throw std::runtime_error(writeError);
        const RendererTolerances* forDriver = c.tolerancesFor(glRenderer);
        const Verdict verdict =
            judge(frame.display, c.referenceFor(index), outDir / (c.fileStem(index) + ".diff.png"),
                  forDriver ? forDriver->tolerances : c.tolerances, update);
        result.outcome = verdict.outcome;
        result.message = verdict.message;
        result.details = verdict.details;
        if (forDriver && !update)
            result.details += "; tolerances for renderer '" + forDriver->renderer + "'";
    } catch (const std::exception& e) {
        result.outcome = SceneTestResult::Outcome::Error;
        result.message = e.what();
    }
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

// Every frame of one case into `results`; a case that cannot run (its scene, settings or
// camera) gives each of its frames that error.
void runCase(Renderer& renderer, SceneCache& scenes, const SceneTestCase& c,
             const SceneTestOptions& options, const std::string& glRenderer,
             std::vector<SceneTestResult>& results) {
    auto fail = [&](const std::string& message) {
        for (size_t i = 0; i < c.times.size(); ++i)
            results.push_back(
                {c.name, c.frameName(i), SceneTestResult::Outcome::Error, message, "", 0.0});
    };
    std::string error;
    CachedScene* cached = cachedScene(renderer, scenes, c.scene, error);
    if (!cached) {
        fail(error);
        return;
    }
    Scene* scene = cached->scene.get();
    // The case's material variant (or the file's materials): scene state, so cases that share
    // the cached scene each set theirs.
    if (std::string variantError = selectMaterialVariant(*scene, c.variant);
        !variantError.empty()) {
        fail(variantError);
        return;
    }
    if (std::string lightError = checkLightIndices(c.settings, scene->lights.size());
        !lightError.empty()) {
        fail("settings: " + lightError);
        return;
    }
    // Every case sets its clips, "all" by default: the cached scene may come from a case that
    // chose others.
    const std::optional<AnimationSelection> clips =
        parseAnimationSelection(c.animation, scene->animations, error);
    if (!clips) {
        fail("animation: " + error);
        return;
    }
    applyAnimationSelection(*scene, *clips);
    std::optional<CameraSource> camera = caseCamera(c, *scene, error);
    if (!camera) {
        fail(error);
        return;
    }
    SequenceRenderer frames(renderer, *scene, cached->gpuScene, std::move(*camera), c.settings,
                            c.fps);
    for (size_t i = 0; i < c.times.size(); ++i)
        results.push_back(runFrame(frames, c, i, options.outputDir, options.update, glRenderer));
}

// One line per frame and the totals on stdout, the JUnit report if asked for. Returns the exit
// code: 2 for any error (the report not written included), else 1 for any failure, else 0.
int reportSuite(const std::string& suiteName, const std::vector<SceneTestResult>& results,
                const SceneTestOptions& options) {
    int passed = 0, failed = 0, errors = 0;
    for (const SceneTestResult& r : results) {
        const char* label = r.outcome == SceneTestResult::Outcome::Passed   ? "PASS "
                            : r.outcome == SceneTestResult::Outcome::Failed ? "FAIL "
                                                                            : "ERROR";
        passed += r.outcome == SceneTestResult::Outcome::Passed;
        failed += r.outcome == SceneTestResult::Outcome::Failed;
        errors += r.outcome == SceneTestResult::Outcome::Error;
        std::cout << label << " " << r.caseName << " " << r.frameName << ": "
                  << (r.message.empty() ? "" : r.message + " | ") << r.details << "\n";
    }
    std::cout << "suite " << suiteName << ": " << passed << " passed, " << failed << " failed, "
              << errors << " errors" << (options.update ? " (references updated)" : "") << "\n";
    if (!options.junit.empty())
        if (std::string writeError = writeJUnitReport(options.junit, suiteName, results);
            !writeError.empty()) {
            std::cerr << "error: " << writeError << "\n";
            return 2;
        }
    return errors ? 2 : failed ? 1 : 0;
}

// The suite file with only the --case names kept; nullopt (the error on stderr) when it does not
// load or a name is not in it.
std::optional<SceneTestSuite> loadChosenCases(const SceneTestOptions& options) {
    std::string error;
    std::optional<SceneTestSuite> suite = loadSceneTestSuite(options.suite, error);
    if (!suite) {
        std::cerr << "error: " << error << "\n";
        return std::nullopt;
    }
    if (!options.cases.empty())
        if (std::string problem = keepOnlyCases(*suite, options.cases, options.suite);
            !problem.empty()) {
            std::cerr << "error: " << problem << "\n";
            return std::nullopt;
        }
    return suite;
}

} // namespace

int runSuite(const SceneTestOptions& options, const std::string& shaderDir) {
    std::optional<SceneTestSuite> suite = loadChosenCases(options);
    if (!suite)
        return 2;
    Renderer renderer(shaderDir);
    const std::string glRenderer = glRendererName(); // picks a case's rendererTolerances
    SceneCache scenes;
    std::vector<SceneTestResult> results;
    for (const SceneTestCase& c : suite->cases)
        runCase(renderer, scenes, c, options, glRenderer, results);
    return reportSuite(suite->name, results, options);
}

std::optional<int> runSuiteQuery(const SceneTestOptions& options) {
    if (!options.mergeJUnit.empty()) {
        std::vector<std::filesystem::path> files(options.mergeJUnit.begin(),
                                                 options.mergeJUnit.end());
        const JUnitReport merged = mergeJUnitReports(files, "merged");
        return reportSuite(merged.suiteName, merged.results, options);
    }
    if (!options.listCases)
        return std::nullopt;
    std::optional<SceneTestSuite> suite = loadChosenCases(options);
    if (!suite)
        return 2;
    for (const SceneTestCase& c : suite->cases)
        std::cout << c.name << "\n";
    return 0;
}

} // namespace penumbra
