#include "render/sequence/CameraSource.h"

namespace penumbra {

CameraSource CameraSource::fromNode(NodeId node) {
    CameraSource source;
    source.mNode = node;
    return source;
}

CameraSource CameraSource::fromPath(CameraPath path) {
    CameraSource source;
    source.mPath = std::move(path);
    return source;
}

CameraSource CameraSource::framing() {
    return CameraSource{};
}

CameraView CameraSource::viewAt(const Scene& scene, double time, double dt, double aspect) const {
    // The previous frame comes from the path too, not from last frame's state, so a frame does
    // not depend on which frames were rendered before it.
    if (mPath)
        return pathView(*mPath, scene, time, time - dt);
    if (mNode.valid())
        return CameraView::fromNode(scene, mNode);
    return CameraView::framing(scene, aspect);
}

ShutterMotion CameraSource::shutterMotion(const Scene& scene, double time, double dt,
                                          double shutter, double aspect) const {
    ShutterMotion motion =
        ShutterMotion::evaluate(scene, ShutterInterval::centred(time, dt, shutter));
    if (mPath) {
        motion.cameraOpen = mPath->sample(motion.interval.open).worldMatrix();
        motion.cameraClose = mPath->sample(motion.interval.close).worldMatrix();
    } else if (mNode.valid()) {
        motion.cameraOpen = motion.openWorld[mNode.index()];
        motion.cameraClose = motion.closeWorld[mNode.index()];
    } else {
        motion.cameraOpen = motion.cameraClose = CameraView::framing(scene, aspect).world;
    }
    return motion;
}

} // namespace penumbra
