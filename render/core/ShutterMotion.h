#pragma once
// The motion of a frame over its shutter interval, for the velocity source `shutter`: every
// node's world matrix and the camera's at the shutter's open and close times, evaluated from
// the animation curves and the camera's own source (not differenced from the previous frame).
//
// Convention: the shutter interval is centred on the frame time t,
//     open = t - s dt / 2,   close = t + s dt / 2   (dt the frame interval, s the shutter),
// which is what previous-frame differencing approximates: its blur spreads +-v s / 2 around the
// pixel with v the motion over one frame interval.

#include "scenegraph/Scene.h"

#include <glm/glm.hpp>

#include <vector>

namespace penumbra {

struct ShutterInterval {
    double open = 0.0, close = 0.0;
    // Centred on `time`: open = time - shutter * frameInterval / 2, close = time + ... .
    static ShutterInterval centred(double time, double frameInterval, double shutter) {
        const double half = 0.5 * shutter * frameInterval;
        return {time - half, time + half};
    }
};

struct ShutterMotion {
    ShutterInterval interval;
    std::vector<glm::dmat4> openWorld, closeWorld; // per node (NodeId::index())
    // Morph weights per node at open and close (Scene::evaluateWeights); empty: no morphs move.
    std::vector<std::vector<float>> openWeights, closeWeights;
    glm::dmat4 cameraOpen{1.0}, cameraClose{1.0}; // camera to world

    // The nodes' matrices from Scene::evaluateWorldMatrices at the interval's ends; the camera
    // matrices are left to the caller (a camera node: openWorld[node], a path: its samples).
    static ShutterMotion evaluate(const Scene& scene, ShutterInterval interval) {
        ShutterMotion motion;
        motion.interval = interval;
        scene.evaluateWorldMatrices(interval.open, motion.openWorld);
        scene.evaluateWorldMatrices(interval.close, motion.closeWorld);
        scene.evaluateWeights(interval.open, motion.openWeights);
        scene.evaluateWeights(interval.close, motion.closeWeights);
        return motion;
    }
};

} // namespace penumbra
