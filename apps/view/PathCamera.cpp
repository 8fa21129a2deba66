#include "PathCamera.h"

namespace penumbra {

CameraView pathCameraView(const CameraPath& path, const Scene& scene, double time,
                          double previousTime) {
    return pathView(path, scene, time, previousTime);
}

} // namespace penumbra
