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

#include "scenegraph/DataFolders.h"

#include "common/CommandLine.h"
#include "common/SettingsOptions.h"

#include <CLI/CLI.hpp>

using namespace penumbra;

int main(int argc, char** argv) {
    CLI::App app{"Interactive viewer for glTF 2.0 scenes: shadows, Phong shading, motion blur"};
    ViewerOptions options;
    options.scenePath = bundledScene(PENUMBRA_DEFAULT_SCENE).string();
    RenderSettings& settings = options.settings;
    bool noVsync = false, noPanel = false;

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
    app.add_option("--animation", options.animation,
                   "which animation clips of the start-up scene play: all, none, or clip "
                   "indices and names separated by commas (0,Walk); the panel changes it")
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

    // Every render setting as in penumbra-render, except the image size: the window sets it.
    addSettingOptions(app, settings, {"width", "height"});
    if (std::optional<int> exitCode = parseCommandLine(app, argc, argv))
        return *exitCode;

    if (options.frames > 0 && options.screenshotPath.empty() &&
        options.windowScreenshotPath.empty()) {
        std::cerr << "error: --frames needs --screenshot and/or --window-screenshot\n";
        return kUsageErrorExitCode;
    }
    options.vsync = !noVsync && options.frames == 0; // batch mode runs as fast as it can
    options.showPanel = !noPanel;

    ViewerApp viewer(std::move(options));
    return viewer.run();
}
