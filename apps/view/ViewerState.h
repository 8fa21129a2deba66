#pragma once
// Everything the control panel shows and edits, owned by ViewerApp: the render settings, the
// clock, the camera choice, per-light switches and the messages shown in the window.

#include "AnimationClock.h"
#include "CameraController.h"
#include "ClipMenu.h"

#include "render/Renderer.h"
#include "render/core/RenderSettings.h"
#include "scenegraph/SceneSummary.h"

#include <deque>
#include <string>
#include <vector>

namespace penumbra {

// RenderSettings has no per-light switches, so the viewer applies these to its copy of the
// scene's lights each frame (disabled: intensity 0 and no shadow map).
struct LightSwitch {
    bool enabled = true;
    bool castsShadows = true;
};

enum class ScreenshotKind { Display, Hdr, Window };

struct ViewerMessage {
    bool error = false;
    std::string text;
};

// ViewerState::cameraChoice values besides the file cameras' indices.
constexpr int kViewerCamera = -1; // the orbit/fly CameraController
constexpr int kPathCamera = -2;   // the loaded camera path

struct ViewerState {
    RenderSettings settings;
    AnimationClock clock;
    CameraController camera;
    int cameraChoice = kViewerCamera; // or kPathCamera, or an index into the file's cameras
    AnimationSelection animation;     // which clips play
    std::vector<ClipMenuEntry> clips; // the Animation section's menu for the scene's clips
    std::vector<LightSwitch> lights;
    bool vsync = true;
    bool showPanel = true;

    std::string scenePath;
    SceneSummary summary;
    std::vector<std::string> cameraNames;  // of the active scene's camera nodes
    std::vector<std::string> lightNames;   // indexed like Scene::lights
    std::vector<std::string> variantNames; // KHR_materials_variants of the active scene
    int variantChoice = -1;                // -1: the file's materials
    FrameStats stats;                      // the last frame's
    float frameMilliseconds = 0.0f;        // wall time between the last two frames

    ScreenshotKind screenshotKind = ScreenshotKind::Display;
    std::string screenshotFolder = ".";
    std::string openPath;       // the panel's "open file" field
    std::string cameraPathName; // the loaded camera path's file, empty: none
    size_t recordedKeys = 0;    // keyframes the path recorder holds
    std::string recordPath = "recorded-path.json";

    std::deque<ViewerMessage> messages; // newest last, a few kept

    // A file loading off the UI thread (SceneLoadJob), drawn as a progress bar.
    struct Loading {
        bool active = false;
        std::string file;  // its name
        std::string stage; // loadStageName()
        uint32_t done = 0, total = 0;
        double seconds = 0.0;
    } loading;

    void report(bool isError, std::string text) {
        messages.push_back({isError, std::move(text)});
        while (messages.size() > 6)
            messages.pop_front();
    }
};

} // namespace penumbra
