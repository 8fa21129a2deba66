#include "PathRecorder.h"

#include "scenegraph/CameraPathJson.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

void PathRecorder::add(double time, const CameraView& view) {
    if (!mKeys.empty() && time <= mKeys.back().time)
        time = mKeys.back().time + 1.0;
    mKeys.push_back(keyframeFromWorldMatrix(time, view.world, view.camera.yfov));
    // One pair of planes for the whole path: enclosing every recorded view's.
    const double zfar = view.camera.infiniteFar() ? 1e6 : view.camera.zfar;
    mZnear = mKeys.size() == 1 ? view.camera.znear : std::min(mZnear, view.camera.znear);
    mZfar = mKeys.size() == 1 ? zfar : std::max(mZfar, zfar);
}

std::optional<CameraPath> PathRecorder::build(std::string& error) const {
    if (mKeys.size() < 2) {
        error = "a camera path needs at least 2 keyframes, " + std::to_string(mKeys.size()) +
                " recorded (K adds one at the current view)";
        return std::nullopt;
    }
    CameraPathOptions options;
    options.znear = mZnear;
    options.zfar = mZfar;
    return CameraPath::create(mKeys, options, error);
}

std::string PathRecorder::save(const std::string& file) const {
    std::string error;
    const std::optional<CameraPath> path = build(error);
    if (!path)
        return "cannot save " + file + ": " + error;
    return saveCameraPath(file, *path);
}

} // namespace penumbra
