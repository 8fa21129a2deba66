#pragma once
// Records a camera path in the viewer: a keyframe at the current view on each "add", then a
// CameraPath to play back or a JSON file (docs/camera-paths.md) to save.
//
// Key times come from the scene clock, so a path recorded while the animation plays stays in
// step with it. When the clock has not moved past the last key (paused, or scrubbed back), the
// key goes one second after the last one, keeping times strictly increasing.

#include "render/core/CameraView.h"
#include "scenegraph/CameraPath.h"

#include <optional>
#include <string>
#include <vector>

namespace penumbra {

class PathRecorder {
public:
    void add(double time, const CameraView& view);
    void clear() { mKeys.clear(); }
    size_t size() const { return mKeys.size(); }
    double lastTime() const { return mKeys.empty() ? 0.0 : mKeys.back().time; }

    // Slerp between keys, clamped ends, the planes of the views recorded. Needs two keys.
    [[nodiscard]] std::optional<CameraPath> build(std::string& error) const;
    // Returns "" or what went wrong.
    [[nodiscard]] std::string save(const std::string& file) const;

private:
    std::vector<CameraKeyframe> mKeys;
    double mZnear = 0.1, mZfar = 1000.0;
};

} // namespace penumbra
