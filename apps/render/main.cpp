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
#include "SequenceRenderer.h"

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

#include "scenegraph/AnimationSelection.h"
#include "scenegraph/DataFolders.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/MaterialVariants.h"

#include "common/CommandLine.h"
#include "common/SettingsOptions.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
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
    if (!sceneTests.suite.empty() && app.count("--variant") > 0)
        return "--variant is not used with --suite: each case takes its own 'variant' "
               "(docs/scene-tests.md)";
    if (!sceneTests.suite.empty())
        if (const std::vector<std::string> given = givenSettingFlags(app); !given.empty())
            return given.front() + " is not used with --suite: each case takes its settings "
                                   "from the suite file (docs/scene-tests.md)";
    return {};
}

// Everything penumbra-render's command line sets.
struct RenderCommand {
    std::string scenePath = bundledScene(PENUMBRA_DEFAULT_SCENE).string();
    std::string output = "penumbra.png";
    int cameraIndex = 0;
    std::string variant; // KHR_materials_variants name; empty: the file's materials
    double time = 0.0, fps = 30.0;
    std::string animation = "all"; // which clips play (scenegraph/AnimationSelection.h)
    bool stats = false, still = false, settingsMarkdown = false;
    int repeat = 1;
    int device = 0;
    bool glDebug = false;
    std::string shaderDir;
    RenderSettings settings;
    SequenceOptions sequence;
    SceneTestOptions sceneTests;
    ReferenceOptions reference;
};

void addOptions(CLI::App& app, RenderCommand& c) {
    app.add_option("scene", c.scenePath, "glTF (.gltf/.glb) file; default: the bundled demo scene");
    app.add_option("-o,--output", c.output,
                   "image to write: .png/.jpg (8-bit sRGB) or .exr "
                   "(linear half float)")
        ->capture_default_str();
    app.add_option("--camera", c.cameraIndex,
                   "index of the glTF camera node (in scene order; default the first); -1 or a "
                   "scene without cameras: frame the scene bounds")
        ->capture_default_str();
    app.add_option("--variant", c.variant,
                   "KHR_materials_variants: the material variant to draw, by name (default: the "
                   "file's own materials)");
    app.add_option("--time", c.time, "scene time in seconds (animations)")->capture_default_str();
    app.add_option("--animation", c.animation,
                   "which animation clips play: all, none, or clip indices and names separated "
                   "by commas (0,Walk), later ones winning a channel both animate; "
                   "penumbra-info lists the clips")
        ->capture_default_str();
    app.add_option("--fps", c.fps,
                   "frame rate: the previous frame for motion blur is at "
                   "time - 1/fps")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--still", c.still,
                 "no motion: the previous frame is the scene at --time too (nothing blurs); "
                 "a single frame only");
    addSettingOptions(app, c.settings);
    app.add_flag("--stats", c.stats,
                 "print per-pass GPU times (of a second, warm frame) and counts");
    app.add_option("--repeat", c.repeat,
                   "with --stats: time this many warm frames, print each pass's median and minimum")
        ->capture_default_str()
        ->check(CLI::Range(1, 10000));
    app.add_option("--device", c.device, "EGL device index")->capture_default_str();
    app.add_flag("--gl-debug", c.glDebug, "debug context; print the driver's KHR_debug messages");
    app.add_flag("--settings-markdown", c.settingsMarkdown,
                 "print the settings table of docs/rendering.md (every setting's default, range, "
                 "flag and suite key) and exit");
    app.add_option("--shaders", c.shaderDir,
                   "shader folder (default: an installed program's share/penumbra/shaders, else "
                   "the source tree's shaders/)");
    app.set_version_flag("--version", std::string("penumbra-render ") + PENUMBRA_VERSION +
                                          "\nshaders: " + ShaderLibrary::defaultFolder().string() +
                                          "\nbundled scene: " + c.scenePath + "\n");
    addSequenceOptions(app, c.sequence);
    addSceneTestOptions(app, c.sceneTests);
    addReferenceOptions(app, c.reference);
}

// "" when the flags go together and name a format we write, else why not (a usage error).
std::string usageError(const CLI::App& app, const RenderCommand& c) {
    if (std::string error = c.settings.validate(); !error.empty())
        return error;
    if (std::string error = modeConflict(app, c.still, c.sequence, c.sceneTests, c.reference);
        !error.empty())
        return error;
    if (!c.sceneTests.suite.empty() && app.count("--animation") > 0)
        return "--animation is not used with --suite: each case names its clips in its "
               "'animation' field (docs/scene-tests.md)";
    if (c.sequence.path.empty() &&
        (!c.sequence.frames.empty() || !c.sequence.video.empty() || c.sequence.skipExisting ||
         c.sequence.printFrames || c.sequence.checkFrames))
        return "--frames, --video, --skip-existing, --print-frames and --check-frames go with "
               "--path";
    if (c.sceneTests.listCases && c.sceneTests.suite.empty())
        return "--list-cases goes with --suite";
    if (!c.sceneTests.mergeJUnit.empty() && c.sceneTests.junit.empty())
        return "--merge-junit needs --junit, the merged report to write";
    if (c.sceneTests.update && c.sceneTests.compare.empty() && c.sceneTests.suite.empty())
        return "--update goes with --compare or --suite";
    // Refuse an unknown image format before spending time on loading and rendering.
    if (std::string ext = std::filesystem::path(c.output).extension().string();
        ext != ".png" && ext != ".jpg" && ext != ".jpeg" && ext != ".exr")
        return "cannot write " + c.output + ": unknown extension '" + ext +
               "' (use .png, .jpg or .exr)";
    return {};
}

// The scene with its warnings printed; nullopt after printing the error.
std::optional<Scene> loadScene(const std::string& path) {
    LoadReport report;
    std::optional<Scene> scene = loadGltf(path, report);
    for (const auto& warning : report.warnings)
        std::cerr << "warning: " << warning << "\n";
    if (!scene)
        std::cerr << "error: " << report.error << "\n";
    return scene;
}

CameraSource cameraSource(NodeId cameraNode) {
    return cameraNode.valid() ? CameraSource::fromNode(cameraNode) : CameraSource::framing();
}

// --suite, --reference, --path and --compare, each in its own command file; nullopt when none
// was asked for. Exit code 2 when one throws (an error, not a failed comparison).
std::optional<int> runOtherMode(const RenderCommand& c, Scene& scene, NodeId cameraNode) {
    try {
        if (!c.sceneTests.suite.empty())
            return runSuite(c.sceneTests, c.shaderDir);
        if (c.reference.report)
            return runReferenceReport(scene, cameraSource(cameraNode), !cameraNode.valid(), c.time,
                                      c.fps, c.settings, c.shaderDir, c.reference);
        if (!c.sequence.path.empty() && c.sceneTests.compare.empty())
            return runSequence(scene, cameraNode, c.sequence, c.output, c.fps, c.settings,
                               c.shaderDir);
        if (!c.sceneTests.compare.empty()) {
            std::string error;
            std::optional<CameraSource> source = cameraSource(cameraNode);
            if (!c.sequence.path.empty())
                source = pathCameraSource(c.sequence.path, cameraNode, error);
            if (!source) {
                std::cerr << "error: " << error << "\n";
                return 2;
            }
            Renderer renderer(c.shaderDir);
            SequenceRenderer frames(renderer, scene, std::move(*source), c.settings, c.fps);
            return runCompare(frames, c.time, c.output, c.sceneTests);
        }
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 2;
    }
    return std::nullopt;
}

// Per pass, in the order the frames ran them, its time in every timed frame; and the frames'
// totals.
struct PassTimes {
    std::vector<std::pair<std::string, std::vector<double>>> passes;
    std::vector<double> totals;

    void add(const FrameStats& frame) {
        double total = 0.0;
        for (const auto& pass : frame.gpuTimes) {
            auto found = std::find_if(passes.begin(), passes.end(),
                                      [&](const auto& entry) { return entry.first == pass.pass; });
            if (found == passes.end())
                found = passes.insert(passes.end(), {pass.pass, {}});
            found->second.push_back(pass.milliseconds);
            total += pass.milliseconds;
        }
        totals.push_back(total);
    }
};

// --stats: the context, the settings that matter most, the last frame's counts and the timings
// (one frame's, or each pass's median and minimum over --repeat frames).
void printStats(const GlContext& context, const RenderSettings& settings, const FrameStats& frame,
                const PassTimes& times, int repeat) {
    std::cout << "context: " << context.description() << ", " << glVersionDescription() << "\n";
    std::cout << "settings: shadow map " << settings.shadows.mapSize << ", pcf "
              << toString(settings.shadows.pcf) << ", blur samples " << settings.motionBlur.samples
              << (settings.motionBlur.bilinearTaps ? " bilinear" : " nearest") << " ("
              << settings.motionBlur.tapsPerPixel << " per pixel of blur), velocity "
              << toString(settings.motionBlur.source) << "\n";
    std::cout << "draws " << frame.drawCount << ", lights " << frame.lightCount << ", shadow maps "
              << frame.shadowMaps;
    if (frame.droppedShadowLights)
        std::cout << " (" << frame.droppedShadowLights << " casters unshadowed)";
    std::cout << "\n";
    std::cout << "passes: shadow " << frame.passes.shadow << " (maps rendered "
              << frame.shadowMapsRendered << ", reused " << frame.shadowMapsReused
              << ", lights culled " << frame.culledShadowLights << "), main " << frame.passes.main
              << ", blur " << frame.passes.blur << ", display " << frame.passes.display << "\n";
    std::cout << "draw calls: shadow " << frame.shadowDraws << ", main " << frame.mainDraws
              << "; program switches " << frame.programSwitches << "\n";
    std::printf("gpu memory: render targets %.2f MiB, shadow maps %.2f MiB\n",
                double(frame.targetBytes) / (1024.0 * 1024.0),
                double(frame.shadowMapBytes) / (1024.0 * 1024.0));
    auto print = [repeat](const char* name, std::vector<double> values) {
        std::sort(values.begin(), values.end());
        const size_t n = values.size();
        if (repeat == 1) {
            std::printf("gpu %-12s %8.3f ms\n", name, values[0]);
            return;
        }
        const double median = n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
        std::printf("gpu %-12s %8.3f ms (median of %zu frames, min %.3f)\n", name, median, n,
                    values[0]);
    };
    for (const auto& [pass, values] : times.passes)
        print(pass.c_str(), values);
    print("total", times.totals);
}

// The single frame at --time (motion from 1/fps earlier unless --still), written to --output.
int renderFrame(RenderCommand& c, Scene& scene, NodeId cameraNode, const GlContext& context) {
    RenderSettings& settings = c.settings;
    scene.update(c.still ? c.time : c.time - 1.0 / c.fps);
    scene.update(c.time);
    const CameraView camera =
        cameraNode.valid() ? CameraView::fromNode(scene, cameraNode)
                           : CameraView::framing(scene, double(settings.width) / settings.height);

    std::optional<ShutterMotion> motion;
    if (settings.motionBlur.source == VelocitySource::Shutter)
        motion = cameraSource(cameraNode)
                     .shutterMotion(scene, c.time, 1.0 / c.fps, settings.motionBlur.shutter,
                                    double(settings.width) / settings.height);
    const ShutterMotion* shutterMotion = motion ? &*motion : nullptr;

    // An EXR file gets the linear HDR image, which a frame that does not blur only keeps
    // when asked.
    const bool exrOutput = std::filesystem::path(c.output).extension() == ".exr";
    settings.keepHdr = settings.keepHdr || exrOutput;
    try {
        Renderer renderer(c.shaderDir);
        GpuSceneHandle gpuScene = renderer.upload(scene);
        // The first frame compiles the shaders; --stats times a second, identical frame so the
        // numbers show the passes alone.
        FrameStats frame = renderer.render(gpuScene, camera, settings, shutterMotion);
        PassTimes times;
        for (int i = 0; c.stats && i < c.repeat; ++i) {
            frame = renderer.render(gpuScene, camera, settings, shutterMotion);
            times.add(frame);
        }
        if (std::string writeError = writeImage(c.output, renderer.readDisplay(),
                                                exrOutput ? renderer.readHdr() : RgbaImageF{});
            !writeError.empty()) {
            std::cerr << "error: " << writeError << "\n";
            return 1;
        }
        std::cout << "wrote " << c.output << " (" << settings.width << "x" << settings.height
                  << ")\n";
        if (c.stats)
            printStats(context, settings, frame, times, c.repeat);
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Render one frame of a glTF 2.0 scene headlessly: shadow maps, Phong shading "
                 "and motion blur"};
    RenderCommand command;
    addOptions(app, command);
    if (std::optional<int> exitCode = parseCommandLine(app, argc, argv))
        return *exitCode;
    if (command.settingsMarkdown) {
        std::cout << settingsMarkdownTable();
        return 0;
    }
    if (std::string error = usageError(app, command); !error.empty()) {
        std::cerr << "error: " << error << "\n";
        return kUsageErrorExitCode;
    }

    if (std::optional<int> exitCode = runSuiteQuery(command.sceneTests))
        return *exitCode;
    std::optional<Scene> scene = loadScene(command.scenePath);
    if (!scene)
        return 1;
    if (std::string error = selectMaterialVariant(*scene, command.variant); !error.empty()) {
        std::cerr << "error: --variant: " << command.scenePath << ": " << error << "\n";
        return kUsageErrorExitCode;
    }
    // The scene decides which clips exist; a suite's cases choose their own.
    if (command.sceneTests.suite.empty()) {
        std::string animationError;
        const std::optional<AnimationSelection> clips =
            parseAnimationSelection(command.animation, scene->animations, animationError);
        if (!clips) {
            std::cerr << "error: --animation " << command.animation << ": " << animationError
                      << "\n";
            return kUsageErrorExitCode;
        }
        applyAnimationSelection(*scene, *clips);
    }
    // The scene decides which light indices exist (a suite checks each case's own scene).
    if (std::string error = checkLightIndices(command.settings, scene->lights.size());
        command.sceneTests.suite.empty() && !error.empty()) {
        std::cerr << "error: --light-shadow-size: " << error << "\n";
        return kUsageErrorExitCode;
    }
    const std::vector<NodeId> cameras = scene->cameraNodes();
    if (cameras.empty())
        command.cameraIndex = -1;
    if (command.cameraIndex >= int(cameras.size())) {
        std::cerr << "error: --camera " << command.cameraIndex << " but the scene has "
                  << cameras.size() << " camera node(s)\n";
        return 1;
    }
    const NodeId cameraNode =
        command.cameraIndex >= 0 ? cameras[size_t(command.cameraIndex)] : NodeId{};

    // --path --print-frames / --check-frames answer from the scene alone, on machines (a
    // scheduler's login node) that may have no GPU.
    if (!command.sequence.path.empty())
        if (std::optional<int> exitCode =
                runSequenceQuery(*scene, cameraNode, command.sequence, command.output, command.fps))
            return *exitCode;

    std::string error;
    auto context =
        EglContext::tryCreate({.deviceIndex = command.device, .debug = command.glDebug}, error);
    if (!context || !(error = loadGlFunctions()).empty()) {
        std::cerr << "error: " << error << "\n";
        return 1;
    }
    if (command.glDebug)
        enableGlDebugLog();

    if (std::optional<int> exitCode = runOtherMode(command, *scene, cameraNode))
        return *exitCode;
    return renderFrame(command, *scene, cameraNode, *context);
}
