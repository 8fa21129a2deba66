#pragma once
// Where a frame's camera comes from: a camera node of the scene (its own animation included), a
// camera path, or a framing of the scene bounds. viewAt() gives the view at a time together with
// its previous frame `dt` earlier, so motion blur follows the frame rate and shutter exactly.
//
//     CameraSource source = CameraSource::fromPath(path);
//     scene.resetHistory(); scene.update(t - dt); scene.update(t);
//     CameraView view = source.viewAt(scene, t, dt, 16.0 / 9.0);

#include "render/core/CameraView.h"
#include "render/core/ShutterMotion.h"
#include "scenegraph/CameraPath.h"

#include <optional>

namespace penumbra {

class CameraSource {
public:
    static CameraSource fromNode(NodeId node);
    static CameraSource fromPath(CameraPath path);
    static CameraSource framing();

    // The scene must already be updated to `time` with its history at time - dt (for nodes).
    CameraView viewAt(const Scene& scene, double time, double dt, double aspect) const;

    // The velocity source `shutter`'s input: every node and this camera at the shutter's open
    // and close times (ShutterInterval::centred(time, dt, shutter)), from the animation curves
    // and the path; a framing camera stays where viewAt() puts it at `time`. The scene must be
    // updated to `time` (framing reads its bounds).
    ShutterMotion shutterMotion(const Scene& scene, double time, double dt, double shutter,
                                double aspect) const;

    const CameraPath* path() const { return mPath ? &*mPath : nullptr; }

private:
    NodeId mNode;
    std::optional<CameraPath> mPath;
};

} // namespace penumbra
