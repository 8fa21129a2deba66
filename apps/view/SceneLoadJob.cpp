#include "SceneLoadJob.h"

#include "SteadySeconds.h"

#include <new>

namespace penumbra {

SceneLoadJob::SceneLoadJob(std::string path)
    : mPath(std::move(path)), mStartSeconds(nowSeconds()), mThread([this] { run(); }) {}

SceneLoadJob::~SceneLoadJob() {
    mProgress.requestCancel();
    if (mThread.joinable())
        mThread.join();
}

double SceneLoadJob::secondsRunning() const {
    return nowSeconds() - mStartSeconds;
}

void SceneLoadJob::run() {
    LoadOptions options;
    options.progress = &mProgress;
    try {
        mScene = loadGltf(mPath, mReport, options);
    } catch (const std::exception& e) { // loadGltf reports, but an allocation may still fail
        mScene.reset();
        mReport.error = mPath + ": " + e.what();
    }
    mFinished.store(true, std::memory_order_release);
}

void SceneLoadJob::cancel() {
    mProgress.requestCancel();
}

void SceneLoadJob::wait() {
    if (mThread.joinable())
        mThread.join();
}

std::optional<Scene> SceneLoadJob::takeScene() {
    return std::move(mScene);
}

} // namespace penumbra
