#pragma once
// One glTF file loading on a worker thread, so the viewer's window keeps drawing (and shows
// how far the load has come) while a large model decodes. The UI thread polls finished(), then
// takes the result; dropping the job cancels the load and waits for the thread.

#include "scenegraph/GltfLoader.h"

#include <atomic>
#include <optional>
#include <string>
#include <thread>

namespace penumbra {

class SceneLoadJob {
public:
    explicit SceneLoadJob(std::string path);
    ~SceneLoadJob(); // cancels and joins
    SceneLoadJob(const SceneLoadJob&) = delete;
    SceneLoadJob& operator=(const SceneLoadJob&) = delete;

    const std::string& path() const { return mPath; }
    LoadProgress::Snapshot progress() const { return mProgress.snapshot(); }
    double secondsRunning() const;

    [[nodiscard]] bool finished() const { return mFinished.load(std::memory_order_acquire); }
    void wait();   // blocks until finished()
    void cancel(); // asks the load to stop at its next image or mesh; it then fails

    // After finished(): the scene (nullopt on failure) and the loader's report.
    [[nodiscard]] std::optional<Scene> takeScene();
    const LoadReport& report() const { return mReport; }

private:
    void run();

    std::string mPath;
    LoadProgress mProgress;
    LoadReport mReport;
    std::optional<Scene> mScene;
    double mStartSeconds;
    std::atomic<bool> mFinished{false};
    std::thread mThread; // last: starts once the members above exist
};

} // namespace penumbra
