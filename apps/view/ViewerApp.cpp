#include "ViewerApp.h"

#include "ImGuiLayer.h"
#include "PathCamera.h"
#include "SceneLoadJob.h"
#include "SteadySeconds.h"

#include "render/Renderer.h"
#include "render/core/SettingsSchema.h"
#include "render/image/ImageIo.h"
#include "render/platform/GlLoader.h"
#include "render/platform/GlfwContext.h"
#include "scenegraph/CameraPathJson.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/MaterialVariants.h"
#include "scenegraph/VertexBounds.h"

#include "common/CommandLine.h"

#include <GLFW/glfw3.h>

#include <cstdio>
#include <iostream>

namespace penumbra {

namespace {

const char* lightTypeName(LightType type) {
    switch (type) {
    case LightType::Directional:
        return "directional";
    case LightType::Point:
        return "point";
    case LightType::Spot:
        return "spot";
    }
    return "?";
}

} // namespace

ViewerApp::ViewerApp(ViewerOptions options) : mOptions(std::move(options)) {
    mState.settings = mOptions.settings;
    mState.vsync = mOptions.vsync;
    mState.showPanel = mOptions.showPanel;
    mState.screenshotFolder = mOptions.screenshotFolder;
    mBatchHdrScreenshot = std::filesystem::path(mOptions.screenshotPath).extension() == ".exr";
    mState.clock.setTime(mOptions.time);
    mState.clock.setPlaying(!mOptions.paused);
}

ViewerApp::~ViewerApp() {
    // GL objects go while the context still exists.
    mGpuScene = GpuSceneHandle();
    mRenderer.reset();
    mImGui.reset();
    mContext.reset();
}

void ViewerApp::startLoad(const std::string& path) {
    mLoadJob.reset(); // cancels a load still running
    mLoadJob = std::make_unique<SceneLoadJob>(path);
    mState.openPath = path;
}

bool ViewerApp::pollLoad() {
    if (!mLoadJob) {
        mState.loading.active = false;
        return false;
    }
    if (!mLoadJob->finished()) {
        const LoadProgress::Snapshot progress = mLoadJob->progress();
        mState.loading = {.active = true,
                          .file = std::filesystem::path(mLoadJob->path()).filename().string(),
                          .stage = loadStageName(progress.stage),
                          .done = progress.done,
                          .total = progress.total,
                          .seconds = mLoadJob->secondsRunning()};
        return false;
    }
    mLoadJob->wait();
    const std::unique_ptr<SceneLoadJob> job = std::move(mLoadJob);
    mState.loading.active = false;
    const LoadReport& report = job->report();
    for (const std::string& warning : report.warnings) {
        std::cerr << "warning: " << warning << "\n";
        mState.report(false, "warning: " + warning);
    }
    std::optional<Scene> loaded = job->takeScene();
    if (!loaded) {
        const bool keeping = !mState.scenePath.empty();
        const std::string message = "cannot open " + job->path() + ": " + report.error +
                                    (keeping ? " (keeping the current scene)" : "");
        std::cerr << "error: " << message << "\n";
        mState.report(true, message);
        return false;
    }
    return adoptScene(std::move(*loaded), job->path());
}

bool ViewerApp::loadSceneNow(const std::string& path) {
    startLoad(path);
    mLoadJob->wait();
    return pollLoad();
}

bool ViewerApp::adoptScene(Scene scene, const std::string& path) {
    mGpuScene = GpuSceneHandle(); // the old upload goes first: it refers to the old Scene
    mScene = std::make_unique<Scene>(std::move(scene));
    if (mRenderer)
        mGpuScene = mRenderer->upload(*mScene);
    mState.scenePath = path;
    mState.openPath = path;
    mFileLights = mScene->lights;
    mState.lights.assign(mFileLights.size(), LightSwitch{});
    mState.lightNames.clear();
    for (size_t i = 0; i < mFileLights.size(); ++i) {
        mState.lights[i].castsShadows = mFileLights[i].castsShadows;
        const std::string name =
            mFileLights[i].name.empty() ? "light " + std::to_string(i) : mFileLights[i].name;
        mState.lightNames.push_back(name + " (" + lightTypeName(mFileLights[i].type) + ")");
    }
    mState.settings.shadows.mapSizePerLight.clear();
    mCameraNodes = mScene->cameraNodes();
    mState.cameraNames.clear();
    for (size_t i = 0; i < mCameraNodes.size(); ++i) {
        const std::string& name = mScene->node(mCameraNodes[i]).name;
        mState.cameraNames.push_back(std::to_string(i) + ": " +
                                     (name.empty() ? std::string("camera") : name));
    }
    mState.variantNames = mScene->materialVariants;
    mState.variantChoice = mScene->selectedMaterialVariant;
    // A new file plays all its clips; --animation chose the start-up scene's (startUp()).
    mState.animation = AnimationSelection{};
    mState.clips = clipMenuEntries(mScene->animations);
    mScene->update(mState.clock.time());
    mState.summary = summarize(*mScene);
    updateDuration();
    std::cout << "loaded " << path << std::endl;
    resetView();
    return true;
}

bool ViewerApp::loadCameraPath(const std::string& file) {
    std::string error;
    std::optional<CameraPath> path = penumbra::loadCameraPath(file, error);
    if (!path) {
        std::cerr << "error: " << error << "\n";
        mState.report(true, "cannot load camera path: " + error);
        return false;
    }
    useCameraPath(std::move(*path), std::filesystem::path(file).filename().string());
    return true;
}

void ViewerApp::useCameraPath(CameraPath path, std::string name) {
    mCameraPath = std::move(path);
    mState.cameraPathName = std::move(name);
    mState.cameraChoice = kPathCamera;
    updateDuration();
    mCut = true;
    mState.report(false, "camera path " + mState.cameraPathName);
}

void ViewerApp::addKeyframe() {
    mRecorder.add(mState.clock.time(), currentView());
    mState.recordedKeys = mRecorder.size();
    char text[64];
    std::snprintf(text, sizeof text, "keyframe %zu at %.3f s", mRecorder.size(),
                  mRecorder.lastTime());
    mState.report(false, text);
}

void ViewerApp::loadDropped(const std::string& file) {
    if (std::filesystem::path(file).extension() == ".json")
        loadCameraPath(file);
    else
        startLoad(file);
}

void ViewerApp::updateDuration() {
    // One clock for the playing clips and the camera path: both loop together.
    double duration = mScene ? playingAnimationsEnd(*mScene) : 0.0;
    if (mCameraPath)
        duration = std::max(duration, mCameraPath->endTime());
    mState.clock.setDuration(duration);
}

void ViewerApp::resetView() {
    const glm::ivec2 size = mContext ? mContext->framebufferSize() : glm::ivec2(1);
    const double aspect = double(std::max(size.x, 1)) / std::max(size.y, 1);
    mState.camera = CameraController();
    if (mScene) // the vertices' bounds, as penumbra-render --camera -1 (CameraView::framing)
        mState.camera.frame(exactWorldBounds(*mScene), aspect);
    mState.cameraChoice =
        mOptions.camera < int(mCameraNodes.size()) ? mOptions.camera : kViewerCamera;
    if (mCameraPath && !mOptions.cameraPathFile.empty())
        mState.cameraChoice = kPathCamera;
    mCut = true;
}

void ViewerApp::frameScene() {
    if (!mScene)
        return;
    const glm::ivec2 size = mContext->framebufferSize();
    mState.camera.frame(exactWorldBounds(*mScene),
                        double(std::max(size.x, 1)) / std::max(size.y, 1));
    mState.cameraChoice = kViewerCamera;
    mCut = true;
}

void ViewerApp::applyLightSwitches() {
    for (size_t i = 0; i < mFileLights.size() && i < mScene->lights.size(); ++i) {
        Light light = mFileLights[i];
        const LightSwitch& s = mState.lights[i];
        light.castsShadows = s.enabled && s.castsShadows && light.castsShadows;
        if (!s.enabled)
            light.intensity = 0.0f; // no per-light enable in RenderSettings: a dark light
        mScene->lights[i] = light;
    }
}

void ViewerApp::handleActions(const PanelActions& actions) {
    if (actions.cut)
        mCut = true;
    if (actions.animationChanged)
        playClips(mState.animation);
    if (actions.frame)
        frameScene();
    if (actions.reset) {
        mState.clock.setTime(mOptions.time);
        resetView();
    }
    if (actions.vsyncChanged)
        glfwSwapInterval(mState.vsync ? 1 : 0);
    if (actions.screenshot)
        mScreenshotRequested = true;
    if (actions.reloadShaders) {
        mRenderer = std::make_unique<Renderer>(mOptions.shaderFolder);
        mLastRenderError.clear();
        mCut = true;
        mState.report(false, "shaders reloaded");
    }
    if (actions.addKeyframe)
        addKeyframe();
    if (actions.clearRecording) {
        mRecorder.clear();
        mState.recordedKeys = 0;
    }
    if (actions.playRecording) {
        std::string error;
        std::optional<CameraPath> path = mRecorder.build(error);
        if (!path) {
            std::cerr << "error: " << error << "\n";
            mState.report(true, error);
        } else {
            useCameraPath(std::move(*path), "recorded");
        }
    }
    if (actions.saveRecording) {
        const std::string error = mRecorder.save(mState.recordPath);
        if (!error.empty()) {
            std::cerr << "error: " << error << "\n";
            mState.report(true, error);
        } else {
            std::cout << "wrote " << mState.recordPath << std::endl;
            mState.report(false, "wrote " + mState.recordPath);
        }
    }
    if (!actions.open.empty())
        startLoad(actions.open);
    if (actions.variantChanged && mScene) // scene state: the next frame draws it
        selectMaterialVariant(*mScene, mState.variantChoice);
}

void ViewerApp::handleMouse(double seconds) {
    GLFWwindow* window = mContext->window();
    glm::dvec2 cursor;
    glfwGetCursorPos(window, &cursor.x, &cursor.y);
    const glm::dvec2 delta = cursor - mLastCursor;
    mLastCursor = cursor;
    const double scroll = mScroll;
    mScroll = 0.0;
    if (!mScene)
        return;
    const Aabb bounds = mScene->worldBounds();

    const bool mouseFree = !mImGui->wantsMouse();
    const bool left = mouseFree && glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT);
    const bool right = mouseFree && glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT);
    const bool middle = mouseFree && glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE);
    const bool shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
                       glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
    glm::dvec3 move(0.0);
    if (!mImGui->wantsKeyboard()) {
        const auto held = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS; };
        move.x = double(held(GLFW_KEY_D)) - double(held(GLFW_KEY_A));
        move.y = double(held(GLFW_KEY_E)) - double(held(GLFW_KEY_Q));
        move.z = double(held(GLFW_KEY_S)) - double(held(GLFW_KEY_W));
    }
    // A drag moves the camera from its second frame on: the cursor may have jumped to where
    // the button went down within the first one.
    const bool buttonDown = left || right || middle;
    const bool dragging = buttonDown && mWasDragging && delta != glm::dvec2(0.0);
    mWasDragging = buttonDown;
    const bool scrolling = mouseFree && scroll != 0.0;
    const bool moving = move != glm::dvec3(0.0);
    if (!dragging && !scrolling && !moving)
        return;

    CameraController& camera = mState.camera;
    if (mState.cameraChoice != kViewerCamera) {
        // Touching the controls leaves the file camera or path: the viewer camera takes over
        // its pose.
        const double time = mState.clock.time();
        camera.takeOver(mState.cameraChoice == kPathCamera
                            ? pathCameraView(*mCameraPath, *mScene, time, time)
                            : CameraView::fromNode(*mScene, mCameraNodes[mState.cameraChoice]),
                        bounds);
        mState.cameraChoice = kViewerCamera;
        mCut = true;
    }
    const double viewportHeight = mContext->framebufferSize().y;
    if (dragging) {
        if (middle || (left && shift) || (right && camera.mode() == CameraMode::Orbit))
            camera.pan(delta.x, delta.y, viewportHeight);
        else if (camera.mode() == CameraMode::Fly)
            camera.look(delta.x, delta.y);
        else
            camera.orbit(delta.x, delta.y);
    }
    if (scrolling)
        camera.dolly(scroll);
    if (moving)
        camera.fly(move, seconds * (shift ? 4.0 : 1.0), bounds);
}

void ViewerApp::onKey(int key) {
    switch (key) {
    case GLFW_KEY_F:
        frameScene();
        break;
    case GLFW_KEY_R:
        mState.clock.setTime(mOptions.time);
        resetView();
        break;
    case GLFW_KEY_SPACE:
        mState.clock.setPlaying(!mState.clock.playing());
        break;
    case GLFW_KEY_TAB:
        mState.camera.setMode(mState.camera.mode() == CameraMode::Orbit ? CameraMode::Fly
                                                                        : CameraMode::Orbit);
        break;
    case GLFW_KEY_C:
        // Cycles viewer camera -> file camera 0 -> 1 -> ... -> camera path -> viewer camera.
        if (mState.cameraChoice == kPathCamera)
            mState.cameraChoice = kViewerCamera;
        else if (mState.cameraChoice + 1 < int(mCameraNodes.size()))
            mState.cameraChoice = mState.cameraChoice + 1;
        else
            mState.cameraChoice = mCameraPath ? kPathCamera : kViewerCamera;
        mCut = true;
        break;
    case GLFW_KEY_K:
        addKeyframe();
        break;
    case GLFW_KEY_H:
        mState.showPanel = !mState.showPanel;
        break;
    case GLFW_KEY_V:
        mState.vsync = !mState.vsync;
        glfwSwapInterval(mState.vsync ? 1 : 0);
        break;
    case GLFW_KEY_LEFT:
    case GLFW_KEY_RIGHT:
        mState.clock.setTime(mState.clock.time() + (key == GLFW_KEY_RIGHT ? 1.0 : -1.0) / 30.0);
        mCut = true;
        break;
    case GLFW_KEY_F12:
    case GLFW_KEY_P:
        mScreenshotRequested = true;
        break;
    case GLFW_KEY_ESCAPE:
        glfwSetWindowShouldClose(mContext->window(), GLFW_TRUE);
        break;
    default:
        break;
    }
}

void ViewerApp::keyCallback(GLFWwindow* window, int key, int, int action, int) {
    auto* app = static_cast<ViewerApp*>(glfwGetWindowUserPointer(window));
    if (action == GLFW_PRESS && app->mImGui && !app->mImGui->wantsKeyboard())
        app->onKey(key);
}

void ViewerApp::scrollCallback(GLFWwindow* window, double, double dy) {
    static_cast<ViewerApp*>(glfwGetWindowUserPointer(window))->mScroll += dy;
}

void ViewerApp::dropCallback(GLFWwindow* window, int count, const char** paths) {
    auto* app = static_cast<ViewerApp*>(glfwGetWindowUserPointer(window));
    for (int i = 0; i < count; ++i)
        app->mDroppedPaths.emplace_back(paths[i]);
}

CameraView ViewerApp::currentView() const {
    if (mState.cameraChoice == kPathCamera && mCameraPath)
        return pathCameraView(*mCameraPath, *mScene, mState.clock.time(), mPreviousTime);
    if (mState.cameraChoice >= 0 && mState.cameraChoice < int(mCameraNodes.size()))
        return CameraView::fromNode(*mScene, mCameraNodes[size_t(mState.cameraChoice)]);
    return mState.camera.view(mScene->worldBounds());
}

bool ViewerApp::renderScene(glm::ivec2 framebufferSize) {
    mState.settings.width = framebufferSize.x;
    mState.settings.height = framebufferSize.y;
    if (mCut) {
        mScene->resetHistory();
        mState.camera.cut();
        mPreviousTime = mState.clock.time();
        mCut = false;
    }
    applyLightSwitches();
    mScene->update(mState.clock.time());
    const CameraView view = currentView();
    // HDR screenshots need the HDR image, which a frame that does not blur (or blurs inside the
    // display pass) keeps only if asked.
    mState.settings.keepHdr = mState.screenshotKind == ScreenshotKind::Hdr || mBatchHdrScreenshot;
    try {
        if (mGpuScene.empty()) // the start-up scene, or a scene adopted before the renderer
            mGpuScene = mRenderer->upload(*mScene);
        mState.stats = mRenderer->render(mGpuScene, view, mState.settings);
        mLastRenderError.clear();
    } catch (const std::exception& e) {
        // Shader errors, settings out of range: show them, keep the window alive.
        if (mLastRenderError != e.what()) {
            mLastRenderError = e.what();
            std::cerr << "error: " << mLastRenderError << "\n";
            mState.report(true, mLastRenderError);
        }
        mLastRenderErrorTime = nowSeconds();
        return false;
    }
    mState.camera.commitFrame();
    mPreviousTime = mState.clock.time();
    const double shadow = mState.stats.gpuMilliseconds("shadow");
    mTimings.push(TimingSeries::Shadow, float(shadow));
    mTimings.push(TimingSeries::Main, float(mState.stats.gpuMilliseconds("main")));
    // The blur is usually gathered inside the display pass, so the graph shows the two together.
    mTimings.push(TimingSeries::MotionBlur, float(mState.stats.gpuMilliseconds("motion-blur") +
                                                  mState.stats.gpuMilliseconds("display")));
    mTimings.push(TimingSeries::Display, float(mState.stats.gpuMilliseconds("display")));
    return true;
}

std::string ViewerApp::nextScreenshotPath() const {
    const char* extension = mState.screenshotKind == ScreenshotKind::Hdr ? "exr" : "png";
    for (int i = 1;; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "penumbra-view-%04d.%s", i, extension);
        const std::filesystem::path path = std::filesystem::path(mState.screenshotFolder) / name;
        std::error_code ignored;
        if (!std::filesystem::exists(path, ignored))
            return path.string();
    }
}

std::string ViewerApp::saveScreenshot(ScreenshotKind kind, const std::string& path,
                                      glm::ivec2 framebufferSize) {
    if (kind == ScreenshotKind::Window)
        return writeImage8(path, mPresenter.readWindow(framebufferSize));
    if (!mHasFrame)
        return "cannot save " + path + ": no frame has been rendered (see the errors above)";
    if (kind == ScreenshotKind::Hdr && std::filesystem::path(path).extension() != ".exr")
        return "cannot save " + path + ": the linear HDR image needs an .exr file";
    // The same call penumbra-render makes: .png/.jpg get the display image, .exr linear HDR.
    const bool exr = std::filesystem::path(path).extension() == ".exr";
    if (exr && !mRenderer->lastFrameHasHdr())
        return "cannot save " + path +
               ": the last frame has no HDR image (choose the HDR "
               "screenshot kind, then render a frame)";
    return writeImage(path, mRenderer->readDisplay(), exr ? mRenderer->readHdr() : RgbaImageF{});
}

void ViewerApp::playClips(const AnimationSelection& clips) {
    mState.animation = clips;
    applyAnimationSelection(*mScene, clips);
    updateDuration();
    mCut = true; // the pose jumps
}

int ViewerApp::applyStartupOptions(bool batch) {
    if (mOptions.animation != "all") {
        std::string error;
        if (const std::optional<AnimationSelection> clips =
                parseAnimationSelection(mOptions.animation, mScene->animations, error)) {
            playClips(*clips);
            // adoptScene() framed the pose of all clips: frame the chosen clips' pose instead,
            // as penumbra-render --camera -1 does.
            mScene->update(mState.clock.time());
            mState.summary = summarize(*mScene);
            resetView();
        } else {
            std::cerr << "error: --animation " << mOptions.animation << ": " << error << "\n";
            if (batch)
                return kUsageErrorExitCode;
            mState.report(true, "--animation " + mOptions.animation + ": " + error);
        }
    }
    if (!mStartupLightSizes.empty()) {
        RenderSettings requested = mState.settings;
        requested.shadows.mapSizePerLight = mStartupLightSizes;
        if (std::string lightError = checkLightIndices(requested, mFileLights.size());
            !lightError.empty()) {
            std::cerr << "error: --light-shadow-size: " << lightError << "\n";
            if (batch)
                return kUsageErrorExitCode;
            mState.report(true, "--light-shadow-size: " + lightError);
        } else {
            mState.settings.shadows.mapSizePerLight = mStartupLightSizes;
        }
    }
    if (mOptions.camera >= int(mCameraNodes.size()) && !mCameraNodes.empty())
        mState.report(true, "--camera " + std::to_string(mOptions.camera) + " but the scene has " +
                                std::to_string(mCameraNodes.size()) + " camera node(s)");
    return 0;
}

int ViewerApp::run() {
    if (std::optional<int> exitCode = startUp())
        return *exitCode;
    return runFrames();
}

std::optional<int> ViewerApp::startUp() {
    std::string error;
    mContext = GlfwContext::tryCreate({.width = mOptions.width,
                                       .height = mOptions.height,
                                       .title = "Penumbra",
                                       .visible = true,
                                       .vsync = mOptions.vsync},
                                      error);
    if (!mContext || !(error = loadGlFunctions()).empty()) {
        std::cerr << "error: " << error << "\n";
        return 1;
    }
    GLFWwindow* window = mContext->window();
    glfwSetWindowUserPointer(window, this);
    glfwSetKeyCallback(window, keyCallback);
    glfwSetScrollCallback(window, scrollCallback);
    glfwSetDropCallback(window, dropCallback);
    mImGui = std::make_unique<ImGuiLayer>(window); // after our callbacks: it chains to them
    mRenderer = std::make_unique<Renderer>(mOptions.shaderFolder);

    const bool batch = mOptions.frames > 0;
    // Loaded (and framed) at --time, as penumbra-render frames the bounds at its --time.
    // A file starts with the global map size; the command line's per-light sizes go with the
    // start-up scene, when its lights have those indices. Batch mode waits for the file (its
    // frames are the test's); otherwise the window draws a progress bar while it loads.
    mStartupLightSizes = std::exchange(mState.settings.shadows.mapSizePerLight, {});
    if (batch) {
        if (!loadSceneNow(mOptions.scenePath))
            return 1;
        if (const int code = applyStartupOptions(batch))
            return code;
        // the last frame lands on --time, the one before it 1/fps earlier
        mState.clock.setTime(mOptions.time - (mOptions.frames - 1) / mOptions.fps);
    } else {
        startLoad(mOptions.scenePath);
        mStartupLoadPending = true;
    }
    if (!mOptions.cameraPathFile.empty() && !loadCameraPath(mOptions.cameraPathFile) && batch)
        return 1;
    if (!mScene) { // nothing to show yet: an empty scene until a file arrives
        mScene = std::make_unique<Scene>();
        (void)mScene->finalize(); // a scene without nodes has nothing finalize() can refuse
    }
    return std::nullopt;
}

int ViewerApp::runFrames() {
    GLFWwindow* window = mContext->window();
    const bool batch = mOptions.frames > 0;
    double lastTime = nowSeconds();
    glfwGetCursorPos(window, &mLastCursor.x, &mLastCursor.y);
    for (int frame = 0; !glfwWindowShouldClose(window); ++frame) {
        glfwPollEvents();
        const double now = nowSeconds();
        const double wallSeconds = now - lastTime;
        lastTime = now;
        mState.frameMilliseconds = float(wallSeconds * 1000.0);
        if (frame > 0)
            mTimings.push(TimingSeries::Frame, mState.frameMilliseconds);

        for (const std::string& path : std::exchange(mDroppedPaths, {}))
            loadDropped(path);
        const bool startup = mStartupLoadPending && mLoadJob && mLoadJob->finished();
        if (pollLoad() && startup)
            applyStartupOptions(batch);
        if (startup)
            mStartupLoadPending = false;

        const glm::ivec2 size = mContext->framebufferSize();
        if (size.x <= 0 || size.y <= 0) { // minimised
            glfwWaitEvents();
            continue;
        }

        mImGui->beginFrame();
        if (mState.showPanel)
            handleActions(mPanel.draw(mState, mTimings));
        else
            mPanel.drawErrorOverlay(mState);
        mPanel.drawLoadingOverlay(mState);
        const double step = batch ? 1.0 / mOptions.fps : wallSeconds;
        if (!batch)
            handleMouse(step);
        if (frame > 0 && mState.clock.advance(step))
            mCut = true; // looped back to the start

        // After a failure, try again once a second rather than every frame.
        const bool retry = mLastRenderError.empty() || now - mLastRenderErrorTime > 1.0;
        if (retry && renderScene(size)) {
            mPresenter.present(mRenderer->displayFramebuffer(), mRenderer->displaySize(), size);
            mHasFrame = true;
        } else if (!mHasFrame || !mLastRenderError.empty()) {
            mPresenter.clear(size);
        }
        mImGui->endFrame();

        if (mScreenshotRequested) {
            mScreenshotRequested = false;
            saveRequestedScreenshot(size);
        }
        if (batch && frame + 1 >= mOptions.frames)
            return saveBatchScreenshots(size);
        mContext->swapBuffers();
    }
    return 0;
}

void ViewerApp::saveRequestedScreenshot(glm::ivec2 size) {
    const std::string path = nextScreenshotPath();
    const std::string saveError = saveScreenshot(mState.screenshotKind, path, size);
    if (!saveError.empty())
        std::cerr << "error: " << saveError << "\n";
    else
        std::cout << "wrote " << path << std::endl; // flushed: scripts wait for it
    mState.report(!saveError.empty(), saveError.empty() ? "wrote " + path : saveError);
}

int ViewerApp::saveBatchScreenshots(glm::ivec2 size) {
    int exitCode = 0;
    const std::pair<ScreenshotKind, std::string> outputs[] = {
        {ScreenshotKind::Display, mOptions.screenshotPath},
        {ScreenshotKind::Window, mOptions.windowScreenshotPath}};
    for (const auto& [kind, path] : outputs) {
        if (path.empty())
            continue;
        const std::string saveError = saveScreenshot(kind, path, size);
        if (!saveError.empty()) {
            std::cerr << "error: " << saveError << "\n";
            exitCode = 1;
        } else {
            std::cout << "wrote " << path << " (" << size.x << "x" << size.y << ")\n";
        }
    }
    if (!mLastRenderError.empty())
        exitCode = 1;
    return exitCode;
}

} // namespace penumbra
