#pragma once
// What the command line asks of the viewer (parsed in main.cpp, used by ViewerApp).

#include "render/core/RenderSettings.h"

#include <string>

namespace penumbra {

struct ViewerOptions {
    std::string scenePath;
    std::string cameraPathFile; // a JSON camera path to start on (docs/camera-paths.md)
    std::string shaderFolder;   // empty: the source tree's shaders/
    int width = 1280;           // window size in screen coordinates
    int height = 720;
    bool vsync = true;
    bool showPanel = true;
    int camera = 0;    // file camera node index; -1 (or no cameras): the orbit camera
    double time = 0.0; // scene time of the first frame (interactive) or the last (--frames)
    std::string animation = "all"; // the start-up scene's clips (scenegraph/AnimationSelection.h)
    bool paused = false;

    // Batch mode (the test's): render `frames` frames at a fixed step of 1/fps ending at `time`,
    // save them through the screenshot path and exit. 0: interactive.
    int frames = 0;
    double fps = 30.0;
    std::string screenshotPath;         // the rendered image (.png/.jpg: display, .exr: linear HDR)
    std::string windowScreenshotPath;   // the window as shown, panel included (.png)
    std::string screenshotFolder = "."; // where the screenshot key writes

    RenderSettings settings;
};

} // namespace penumbra
