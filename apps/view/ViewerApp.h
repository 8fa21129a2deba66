#pragma once
// The viewer's loop: window + context, scene loading off the UI thread (command line, panel,
// drag and drop), camera and animation input, one Renderer frame per window frame, the panel
// on top, and screenshots. Batch mode (ViewerOptions::frames > 0) renders a fixed number of frames
// at a fixed step, saves the screenshots and returns, which is how the test drives it.
//
//     ViewerApp viewer(options);
//     return viewer.run();

#include "ControlPanel.h"
#include "FramePresenter.h"
#include "PathRecorder.h"
#include "TimingHistory.h"
#include "ViewerOptions.h"
#include "ViewerState.h"

#include "render/GpuSceneHandle.h"

#include "scenegraph/CameraPath.h"
#include "scenegraph/Scene.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

struct GLFWwindow;

namespace penumbra {

class GlfwContext;
class ImGuiLayer;
class Renderer;
class SceneLoadJob;

class ViewerApp {
public:
    explicit ViewerApp(ViewerOptions options);
    ~ViewerApp();
    ViewerApp(const ViewerApp&) = delete;
    ViewerApp& operator=(const ViewerApp&) = delete;

    // Returns the process exit code: 0, or 1 when the window, context or (batch mode) the
    // scene or a screenshot failed.
    [[nodiscard]] int run();

private:
    // The steps of run(): the window, context and start-up scene (an exit code when it cannot
    // go on), then the frame loop (its exit code).
    [[nodiscard]] std::optional<int> startUp();
    [[nodiscard]] int runFrames();
    void saveRequestedScreenshot(glm::ivec2 size);           // the panel's button or the key
    [[nodiscard]] int saveBatchScreenshots(glm::ivec2 size); // --screenshot, --window-screenshot
    // Starts loading `path` on a worker thread (a load already running is cancelled); the
    // window keeps drawing, with a progress bar, until pollLoad() adopts the result.
    void startLoad(const std::string& path);
    // Adopts a finished load: the new scene (a cut), or on failure the reason, keeping the
    // current scene. Returns false while nothing finished or when the load failed.
    bool pollLoad();
    bool adoptScene(Scene scene, const std::string& path);
    // Loads `path` and waits for it (start-up in batch mode); pollLoad()'s result.
    bool loadSceneNow(const std::string& path);
    // The command line's --animation, per-light shadow sizes and --camera, checked on the
    // start-up scene: returns the exit code for batch mode (0: fine).
    int applyStartupOptions(bool batch);
    // Loads a JSON camera path and switches to it; on failure reports why and keeps the old.
    bool loadCameraPath(const std::string& file);
    void useCameraPath(CameraPath path, std::string name);
    void addKeyframe();
    void loadDropped(const std::string& file); // .json: camera path, else a scene
    void updateDuration(); // the clock loops over the playing clips and the camera path
    // Plays these clips from now on: the clock's loop follows them, and the pose jump is a cut.
    void playClips(const AnimationSelection& clips);
    void resetView();  // the start-up camera choice and framing, the start-up time
    void frameScene(); // the viewer camera, framed on the bounds
    void applyLightSwitches();
    void handleActions(const PanelActions& actions);
    void handleMouse(double seconds);
    void onKey(int key);
    CameraView currentView() const; // of the chosen camera, at the scene's current state
    [[nodiscard]] bool renderScene(glm::ivec2 framebufferSize); // false: an error is shown
    std::string nextScreenshotPath() const;
    // Writes the image `kind` names to `path`; returns the error, empty on success.
    [[nodiscard]] std::string saveScreenshot(ScreenshotKind kind, const std::string& path,
                                             glm::ivec2 framebufferSize);

    static void keyCallback(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void scrollCallback(GLFWwindow* window, double dx, double dy);
    static void dropCallback(GLFWwindow* window, int count, const char** paths);

    ViewerOptions mOptions;
    ViewerState mState;
    std::unique_ptr<GlfwContext> mContext;
    std::unique_ptr<ImGuiLayer> mImGui;
    std::unique_ptr<Renderer> mRenderer;
    std::unique_ptr<Scene> mScene;
    GpuSceneHandle mGpuScene; // mScene's upload (declared after it: it refers to the Scene)
    std::unique_ptr<SceneLoadJob> mLoadJob; // the file loading now, if any
    bool mStartupLoadPending = false;       // mLoadJob is the command line's scene
    std::vector<int> mStartupLightSizes;    // --light-shadow-size, for the start-up scene
    std::vector<Light> mFileLights;         // the lights as loaded; switches apply on a copy
    std::vector<NodeId> mCameraNodes;
    std::optional<CameraPath> mCameraPath;
    double mPreviousTime = 0.0; // the clock at the last rendered frame (the path's blur)
    PathRecorder mRecorder;
    ControlPanel mPanel;
    FramePresenter mPresenter;
    TimingHistory mTimings;

    bool mCut = true; // the next frame starts a new motion history
    bool mHasFrame = false;
    bool mScreenshotRequested = false;
    bool mBatchHdrScreenshot = false; // --screenshot names an .exr file
    std::string mLastRenderError;
    double mLastRenderErrorTime = -1e9;
    std::vector<std::string> mDroppedPaths;
    double mScroll = 0.0;
    glm::dvec2 mLastCursor{0.0};
    bool mWasDragging = false; // a mouse button was down over the scene last frame
};

} // namespace penumbra
