#include "PathCamera.h"

namespace penumbra {

CameraView pathCameraView(const CameraPath& path, double time, double previousTime) {
    const CameraPose pose = path.sample(time);
    CameraView view;
    view.world = pose.worldMatrix();
    view.previousWorld = path.sample(previousTime).worldMatrix();
    view.camera.type = Camera::Type::Perspective;
    view.camera.yfov = pose.yfov;
    view.camera.znear = path.options().znear;
    view.camera.zfar = path.options().zfar;
    return view;
}

} // namespace penumbra
