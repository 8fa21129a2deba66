// penumbra-view: the interactive viewer. A window with the scene, an orbit/fly camera and a
// Dear ImGui panel with every render setting (docs/viewer.md).
//
//     penumbra-view scene.glb
//     penumbra-view --width 320 --height 240 --frames 3 --time 1 --screenshot out.png
//
// The second form renders 3 frames at 1/fps steps ending at --time, writes the screenshot and
// exits: the same frame penumbra-render makes for that camera, size and time.

#include "ViewerApp.h"
#include "ViewerOptions.h"

#include "render/core/RenderPresets.h"
#include "scenegraph/DataFolders.h"

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>

#include <map>

using namespace penumbra;

int main(int argc, char** argv) {
    CLI::App app{"Interactive viewer for glTF 2.0 scenes: shadows, Phong shading, motion blur"};
    ViewerOptions options;
    options.scenePath = bundledScene(PENUMBRA_DEFAULT_SCENE).string();
    RenderSettings& settings = options.settings;
    bool noVsync = false, noPanel = false, noShadows = false, noBlur = false;

    app.add_option("scene", options.scenePath,
                   "glTF (.gltf/.glb) file; default: the bundled demo scene");
    app.add_option("--width", options.width, "window width")
        ->capture_default_str()
        ->check(CLI::Range(1, 16384));
    app.add_option("--height", options.height, "window height")
        ->capture_default_str()
        ->check(CLI::Range(1, 16384));
    app.add_option("--camera", options.camera,
                   "glTF camera node to start with (scene order); -1: the viewer's orbit camera "
                   "framing the scene (also used when the file has no camera)")
        ->capture_default_str();
    app.add_option("--path", options.cameraPathFile,
                   "JSON camera path to play (docs/camera-paths.md), on the scene's clock");
    app.add_option("--time", options.time,
                   "scene time in seconds at start (with --frames: of the last frame)")
        ->capture_default_str();
    app.add_flag("--paused", options.paused, "start with the animation paused");
    app.add_flag("--no-vsync", noVsync, "swap without waiting for the display");
    app.add_flag("--no-panel", noPanel, "start with the control panel hidden (H toggles it)");
    app.add_option("--shaders", options.shaderFolder,
                   "shader folder (default: the source tree's shaders/)");
    app.add_option("--screenshot-folder", options.screenshotFolder,
                   "where the screenshot key (F12/P) writes penumbra-view-NNNN.png/.exr")
        ->capture_default_str();

    app.add_option("--frames", options.frames,
                   "batch mode: render this many frames at 1/fps steps ending at --time, save "
                   "--screenshot/--window-screenshot and exit")
        ->check(CLI::PositiveNumber);
    app.add_option("--fps", options.fps, "batch mode frame rate (motion blur interval)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--screenshot", options.screenshotPath,
                   "batch mode: the rendered image (.png/.jpg sRGB, .exr linear HDR)");
    app.add_option("--window-screenshot", options.windowScreenshotPath,
                   "batch mode: the window as shown, panel included (.png)");

    app.add_flag("--no-shadows", noShadows, "start with shadow mapping off");
    app.add_flag("--no-blur", noBlur, "start with motion blur off");
    // Applied while parsing, so the flags below still override the preset's knobs.
    app.add_option_function<std::string>(
           "--preset",
           [&settings](const std::string& name) {
               settings = withPreset(settings, presetNames().at(name));
           },
           "fast, balanced or accurate (docs/benchmark.md); later flags override its knobs")
        ->check(CLI::IsMember(presetNames()))
        ->trigger_on_parse();
    app.add_option("--shadow-size", settings.shadows.mapSize, "shadow map resolution")
        ->capture_default_str()
        ->check(CLI::Range(1, 8192));
    app.add_option("--pcf", settings.shadows.pcf,
                   "shadow filter: nearest, hw, grid4, grid16, grid64, poisson")
        ->transform(CLI::CheckedTransformer(pcfModeNames(), CLI::ignore_case));
    app.add_option("--blur-samples", settings.motionBlur.samples, "motion-blur taps per pixel")
        ->capture_default_str()
        ->check(CLI::Range(1, 64));
    app.add_option("--shutter", settings.motionBlur.shutter, "fraction of the frame interval")
        ->capture_default_str()
        ->check(CLI::Range(0.0, 1.0));
    if (std::optional<int> exitCode = parseCommandLine(app, argc, argv))
        return *exitCode;

    if (options.frames > 0 && options.screenshotPath.empty() &&
        options.windowScreenshotPath.empty()) {
        std::cerr << "error: --frames needs --screenshot and/or --window-screenshot\n";
        return 1;
    }
    options.vsync = !noVsync && options.frames == 0; // batch mode runs as fast as it can
    options.showPanel = !noPanel;
    settings.shadows.enabled = !noShadows;
    settings.motionBlur.enabled = !noBlur;

    ViewerApp viewer(std::move(options));
    return viewer.run();
}
