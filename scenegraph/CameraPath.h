#pragma once
// A camera path: keyframes of time, position, orientation and vertical field of view, sampled
// at any time. Pure math (no GL); docs/camera-paths.md describes the JSON form and the maths.
//
//     std::string error;
//     std::optional<CameraPath> path = CameraPath::create(keys, CameraPathOptions{}, error);
//     CameraPose pose = path->sample(2.5);            // seconds
//     glm::dmat4 cameraToWorld = pose.worldMatrix();  // the camera looks down its -Z
//
// Positions follow a C1 centripetal Catmull-Rom spline (CatmullRomSpline), orientations a
// shortest-path slerp or squad between the keys (or look at a target spline), the field of view
// is linear between keys. Time first wraps (Loop) or clamps (Clamp), then passes the ease curve,
// then optionally the arc-length table, which makes the speed constant.

#include "CatmullRomSpline.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>
#include <string>
#include <vector>

namespace penumbra {

struct CameraKeyframe {
    double time = 0.0; // seconds
    glm::dvec3 position{0.0};
    // Camera to world rotation (the camera looks down -Z, +Y up). Derived from `target` when
    // that is set.
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    std::optional<glm::dvec3> target; // a look-at keyframe: the point the camera looks at
    glm::dvec3 up{0.0, 1.0, 0.0};     // for look-at keyframes
    double yfov = 0.8;                // vertical field of view, radians (as glTF)
};

enum class OrientationBlend {
    Slerp,  // shortest-path spherical linear interpolation between neighbouring keys
    Squad,  // spherical cubic (Shoemake): C1 angular velocity across keys
    LookAt, // every key has a target; targets follow their own spline and the camera looks at it
};

enum class PathEnds {
    Clamp, // before the first / after the last key: hold that key
    Loop,  // repeat with period last.time - first.time (the last key must repeat the first)
};

struct CameraPathOptions {
    OrientationBlend orientation = OrientationBlend::Slerp;
    PathEnds ends = PathEnds::Clamp;
    // Moves at constant speed along the curve: key times then only fix the start and the end
    // (orientation and field of view stay attached to the positions of their keys).
    bool constantSpeed = false;
    double easeIn = 0.0;  // seconds of constant acceleration from rest at the start
    double easeOut = 0.0; // seconds of constant deceleration to rest at the end
    // Clip planes; unset, each follows the scene's bounds frame by frame (clipPlanesAround()
    // in render/core/CameraView.h), as a framing camera's do.
    std::optional<double> znear;
    std::optional<double> zfar;
};

struct CameraPose {
    glm::dvec3 position{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
    double yfov = 0.8;

    glm::dmat4 worldMatrix() const; // camera to world
};

// The orientation of a camera at `position` looking at `target`; nullopt when the two coincide
// or the view direction is parallel to `up`.
[[nodiscard]] std::optional<glm::dquat> lookAtOrientation(glm::dvec3 position, glm::dvec3 target,
                                                          glm::dvec3 up);

// A keyframe at a camera's current view (the viewer's "add keyframe"): position and rotation
// of a camera-to-world matrix (scale, if any, is divided out).
CameraKeyframe keyframeFromWorldMatrix(double time, const glm::dmat4& cameraToWorld, double yfov);

class CameraPath {
public:
    // Checks the keys (at least 2, strictly increasing times, field of view in (0, pi), look-at
    // targets away from their positions, loops closed, eases that fit) and builds the splines
    // and the arc-length table. On failure returns nullopt and says which keyframe and field.
    [[nodiscard]] static std::optional<CameraPath>
    create(std::vector<CameraKeyframe> keys, CameraPathOptions options, std::string& error);

    CameraPose sample(double time) const;

    // Time (after wrapping or clamping, easing and the arc-length table) to the key-time
    // parameter the splines are evaluated at. Equals `time` inside the keys when there is no
    // ease and no constant speed.
    double keyParameter(double time) const;

    double startTime() const { return mKeys.front().time; }
    double endTime() const { return mKeys.back().time; }
    double duration() const { return endTime() - startTime(); }
    double length() const { return mLength; } // arc length of the whole position curve

    const std::vector<CameraKeyframe>& keyframes() const { return mKeys; }
    const CameraPathOptions& options() const { return mOptions; }

private:
    CameraPath() = default;
    glm::dquat orientationAt(double u) const;
    double easedProgress(double progress) const; // [0, 1] -> [0, 1]
    double keyParameterAtLength(double length) const;
    double lengthBetween(double u0, double u1) const; // Gauss-Legendre on one table step

    std::vector<CameraKeyframe> mKeys;
    CameraPathOptions mOptions;
    CatmullRomSpline mPositions;
    CatmullRomSpline mTargets;          // LookAt only
    std::vector<glm::dquat> mRotations; // sign-aligned so neighbours are on one hemisphere
    std::vector<glm::dquat> mSquadControls;
    std::vector<double> mTableU;      // dense key-time samples...
    std::vector<double> mTableLength; // ...and the arc length from the start to each
    double mLength = 0.0;
};

} // namespace penumbra
