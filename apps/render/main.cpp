// penumbra-render: renders one frame of a glTF scene headlessly (EGL) to an image file.
//
//     penumbra-render scene.gltf -o out.png --width 1280 --height 720 --time 1.5 --stats
//
// Motion blur needs the previous frame: the scene is updated at t - 1/fps, then at t, and the
// frame at t is rendered with the velocities between the two.
//
// --reference prints the frame's error against the shadow and motion-blur references
// (ReferenceCommand, docs/references.md).
//
// --path renders an image sequence along a camera path (SequenceCommand), --compare and --suite
// run scene tests (SceneTestCommand); see docs/camera-paths.md and docs/scene-tests.md.

#include "ReferenceCommand.h"
#include "SceneTestCommand.h"
#include "SequenceCommand.h"

#include "render/Renderer.h"
#include "render/core/CameraView.h"
#include "render/core/RenderPresets.h"
#include "render/core/RenderSettings.h"
#include "render/gl/Program.h"
#include "render/image/ImageIo.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlDebugLog.h"
#include "render/platform/GlLoader.h"
#include "render/sequence/CameraSource.h"

#include "scenegraph/DataFolders.h"
#include "scenegraph/GltfLoader.h"

#include "common/CommandLine.h"
#include "common/SettingsOptions.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

using namespace penumbra;

namespace {

// "" or why the flags given do not go together: --still shapes one frame's motion, and a suite
// takes its settings from its file, so neither would be used.
std::string modeConflict(const CLI::App& app, bool still, const SequenceOptions& sequence,
                         const SceneTestOptions& sceneTests, const ReferenceOptions& reference) {
    const char* otherMode = !sceneTests.suite.empty()     ? "--suite"
                            : !sceneTests.compare.empty() ? "--compare"
                            : !sequence.path.empty()      ? "--path"
                            : reference.report            ? "--reference"
                                                          : nullptr;
    if (still && otherMode)
        return std::string("--still renders a single frame without motion; ") + otherMode +
               " renders each frame's motion from 1/fps earlier (use --no-blur for frames "
               "without blur)";
    if (!sceneTests.suite.empty())
        if (const std::vector<std::string> given = givenSettingFlags(app); !given.empty())
            return given.front() + " is not used with --suite: each case takes its settings "
                                   "from the suite file (docs/scene-tests.md)";
    return {};
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Render one frame of a glTF 2.0 scene headlessly: shadow maps, Phong shading "
                 "and motion blur"};
    std::string scenePath = bundledScene(PENUMBRA_DEFAULT_SCENE).string();
    std::string output = "penumbra.png";
    int cameraIndex = 0;
    double time = 0.0, fps = 30.0;
    bool stats = false, still = false, settingsMarkdown = false;
    int device = 0;
    std::string shaderDir;
    RenderSettings settings;

    app.add_option("scene", scenePath, "glTF (.gltf/.glb) file; default: the bundled demo scene");
    app.add_option("-o,--output", output,
                   "image to write: .png/.jpg (8-bit sRGB) or .exr "
                   "(linear half float)")
        ->capture_default_str();
    app.add_option("--camera", cameraIndex,
                   "index of the glTF camera node (in scene order; default the first); -1 or a "
                   "scene without cameras: frame the scene bounds")
        ->capture_default_str();
    app.add_option("--time", time, "scene time in seconds (animations)")->capture_default_str();
    app.add_option("--fps", fps,
                   "frame rate: the previous frame for motion blur is at "
                   "time - 1/fps")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--still", still,
                 "no motion: the previous frame is the scene at --time too (nothing blurs); "
                 "a single frame only");
    addSettingOptions(app, settings);
    app.add_flag("--stats", stats, "print per-pass GPU times (of a second, warm frame) and counts");
    int repeat = 1;
    app.add_option("--repeat", repeat,
                   "with --stats: time this many warm frames, print each pass's median and minimum")
        ->capture_default_str()
        ->check(CLI::Range(1, 10000));
    app.add_option("--device", device, "EGL device index")->capture_default_str();
    bool glDebug = false;
    app.add_flag("--gl-debug", glDebug, "debug context; print the driver's KHR_debug messages");
    app.add_flag("--settings-markdown", settingsMarkdown,
                 "print the settings table of docs/rendering.md (every setting's default, range, "
                 "flag and suite key) and exit");
    app.add_option("--shaders", shaderDir,
                   "shader folder (default: an installed program's share/penumbra/shaders, else "
                   "the source tree's shaders/)");
    app.set_version_flag("--version", std::string("penumbra-render ") + PENUMBRA_VERSION +
                                          "\nshaders: " + ShaderLibrary::defaultFolder().string() +
                                          "\nbundled scene: " + scenePath + "\n");
    SequenceOptions sequence;
    addSequenceOptions(app, sequence);
    SceneTestOptions sceneTests;
    addSceneTestOptions(app, sceneTests);
    ReferenceOptions referenceOptions;
    addReferenceOptions(app, referenceOptions);
    if (std::optional<int> exitCode = parseCommandLine(app, argc, argv))
        return *exitCode;

    if (settingsMarkdown) {
        std::cout << settingsMarkdownTable();
        return 0;
    }
    if (std::string error = settings.validate(); !error.empty()) {
        std::cerr << "error: " << error << "\n";
        return kUsageErrorExitCode;
    }
    if (std::string error = modeConflict(app, still, sequence, sceneTests, referenceOptions);
        !error.empty()) {
        std::cerr << "error: " << error << "\n";
        return kUsageErrorExitCode;
    }
    if (sequence.path.empty() && (!sequence.frames.empty() || !sequence.video.empty())) {
        std::cerr << "error: --frames and --video go with --path\n";
        return kUsageErrorExitCode;
    }
    if (sceneTests.update && sceneTests.compare.empty() && sceneTests.suite.empty()) {
        std::cerr << "error: --update goes with --compare or --suite\n";
        return kUsageErrorExitCode;
    }
    // Refuse an unknown image format before spending time on loading and rendering.
    if (std::string ext = std::filesystem::path(output).extension().string();
        ext != ".png" && ext != ".jpg" && ext != ".jpeg" && ext != ".exr") {
        std::cerr << "error: cannot write " << output << ": unknown extension '" << ext
                  << "' (use .png, .jpg or .exr)\n";
        return kUsageErrorExitCode;
    }

    LoadReport report;
    std::optional<Scene> scene = loadGltf(scenePath, report);
    for (const auto& warning : report.warnings)
        std::cerr << "warning: " << warning << "\n";
    if (!scene) {
        std::cerr << "error: " << report.error << "\n";
        return 1;
    }

    std::string error;
    auto context = EglContext::tryCreate({.deviceIndex = device, .debug = glDebug}, error);
    if (!context || !(error = loadGlFunctions()).empty()) {
        std::cerr << "error: " << error << "\n";
        return 1;
    }
    if (glDebug)
        enableGlDebugLog();

    // The scene decides which light indices exist (a suite checks each case's own scene).
    if (std::string error = checkLightIndices(settings, scene->lights.size());
        sceneTests.suite.empty() && !error.empty()) {
        std::cerr << "error: --light-shadow-size: " << error << "\n";
        return kUsageErrorExitCode;
    }

    const std::vector<NodeId> cameras = scene->cameraNodes();
    if (cameras.empty())
        cameraIndex = -1;
    if (cameraIndex >= int(cameras.size())) {
        std::cerr << "error: --camera " << cameraIndex << " but the scene has " << cameras.size()
                  << " camera node(s)\n";
        return 1;
    }

    try {
        if (!sceneTests.suite.empty())
            return runSuite(sceneTests, shaderDir);
        const NodeId cameraNode = cameraIndex >= 0 ? cameras[size_t(cameraIndex)] : NodeId{};
        if (referenceOptions.report)
            return runReferenceReport(
                *scene,
                cameraNode.valid() ? CameraSource::fromNode(cameraNode) : CameraSource::framing(),
                !cameraNode.valid(), time, fps, settings, shaderDir, referenceOptions);
        if (!sequence.path.empty() && sceneTests.compare.empty())
            return runSequence(*scene, cameraNode, sequence, output, fps, settings, shaderDir);
        if (!sceneTests.compare.empty()) {
            std::optional<CameraSource> source =
                cameraNode.valid() ? CameraSource::fromNode(cameraNode) : CameraSource::framing();
            if (!sequence.path.empty())
                source = pathCameraSource(sequence.path, cameraNode, error);
            if (!source) {
                std::cerr << "error: " << error << "\n";
                return 2;
            }
            Renderer renderer(shaderDir);
            SequenceRenderer frames(renderer, *scene, std::move(*source), settings, fps);
            return runCompare(frames, time, output, sceneTests);
        }
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }

    scene->update(still ? time : time - 1.0 / fps);
    scene->update(time);
    const CameraView camera =
        cameraIndex >= 0 ? CameraView::fromNode(*scene, cameras[size_t(cameraIndex)])
                         : CameraView::framing(*scene, double(settings.width) / settings.height);

    std::optional<ShutterMotion> motion;
    if (settings.motionBlur.source == VelocitySource::Shutter) {
        const CameraSource source = cameraIndex >= 0
                                        ? CameraSource::fromNode(cameras[size_t(cameraIndex)])
                                        : CameraSource::framing();
        motion = source.shutterMotion(*scene, time, 1.0 / fps, settings.motionBlur.shutter,
                                      double(settings.width) / settings.height);
    }
    const ShutterMotion* shutterMotion = motion ? &*motion : nullptr;

    // An EXR file gets the linear HDR image, which a frame that does not blur only keeps
    // when asked.
    const bool exrOutput = std::filesystem::path(output).extension() == ".exr";
    settings.keepHdr = settings.keepHdr || exrOutput;
    try {
        Renderer renderer(shaderDir);
        // The first frame compiles the shaders and uploads the scene; --stats times a second,
        // identical frame so the numbers show the passes alone.
        FrameStats frame = renderer.render(*scene, camera, settings, shutterMotion);
        // Per pass, in the order the frames ran them, its time in every timed frame.
        std::vector<std::pair<std::string, std::vector<double>>> passTimes;
        std::vector<double> totals;
        for (int i = 0; stats && i < repeat; ++i) {
            frame = renderer.render(*scene, camera, settings, shutterMotion);
            double total = 0.0;
            for (const auto& pass : frame.gpuTimes) {
                auto found =
                    std::find_if(passTimes.begin(), passTimes.end(),
                                 [&](const auto& entry) { return entry.first == pass.pass; });
                if (found == passTimes.end())
                    found = passTimes.insert(passTimes.end(), {pass.pass, {}});
                found->second.push_back(pass.milliseconds);
                total += pass.milliseconds;
            }
            totals.push_back(total);
        }
        if (std::string writeError = writeImage(output, renderer.readDisplay(),
                                                exrOutput ? renderer.readHdr() : RgbaImageF{});
            !writeError.empty()) {
            std::cerr << "error: " << writeError << "\n";
            return 1;
        }
        std::cout << "wrote " << output << " (" << settings.width << "x" << settings.height
                  << ")\n";
        if (stats) {
            std::cout << "context: " << context->description() << ", " << glVersionDescription()
                      << "\n";
            std::cout << "settings: shadow map " << settings.shadows.mapSize << ", pcf "
                      << toString(settings.shadows.pcf) << ", blur samples "
                      << settings.motionBlur.samples
                      << (settings.motionBlur.bilinearTaps ? " bilinear" : " nearest")
                      << ", velocity " << toString(settings.motionBlur.source) << "\n";
            std::cout << "draws " << frame.drawCount << ", lights " << frame.lightCount
                      << ", shadow maps " << frame.shadowMaps;
            if (frame.droppedShadowLights)
                std::cout << " (" << frame.droppedShadowLights << " casters unshadowed)";
            std::cout << "\n";
            std::cout << "passes: shadow " << frame.passes.shadow << " (maps rendered "
                      << frame.shadowMapsRendered << ", reused " << frame.shadowMapsReused
                      << ", lights culled " << frame.culledShadowLights << "), main "
                      << frame.passes.main << ", blur " << frame.passes.blur << ", display "
                      << frame.passes.display << "\n";
            std::cout << "draw calls: shadow " << frame.shadowDraws << ", main " << frame.mainDraws
                      << "; program switches " << frame.programSwitches << "\n";
            std::printf("gpu memory: render targets %.2f MiB, shadow maps %.2f MiB\n",
                        double(frame.targetBytes) / (1024.0 * 1024.0),
                        double(frame.shadowMapBytes) / (1024.0 * 1024.0));
            auto print = [repeat](const char* name, std::vector<double> times) {
                std::sort(times.begin(), times.end());
                const size_t n = times.size();
                if (repeat == 1) {
                    std::printf("gpu %-12s %8.3f ms\n", name, times[0]);
                    return;
                }
                const double median = n % 2 ? times[n / 2] : (times[n / 2 - 1] + times[n / 2]) / 2;
                std::printf("gpu %-12s %8.3f ms (median of %zu frames, min %.3f)\n", name, median,
                            n, times[0]);
            };
            for (const auto& [pass, times] : passTimes)
                print(pass.c_str(), times);
            print("total", totals);
        }
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
