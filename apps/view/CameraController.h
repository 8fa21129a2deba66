#pragma once
// The viewer's own camera: orbit / pan / dolly around a target, or fly (WASD + mouse look).
// Both modes share one state (target, distance, yaw, pitch), so switching between them keeps
// the view. Near and far planes follow the scene bounds, so any scene size gets usable depth.
//
//     CameraController camera;
//     camera.frame(exactWorldBounds(scene), aspect);  // "F"
//     camera.orbit(dx, dy);                           // mouse drag, pixels
//     CameraView view = camera.view(scene.worldBounds());
//     renderer.render(gpuScene, view, settings);
//     camera.commitFrame();                           // this frame becomes "previous"

#include "render/core/CameraView.h"
#include "scenegraph/Bounds.h"

#include <glm/glm.hpp>

namespace penumbra {

enum class CameraMode { Orbit, Fly };

class CameraController {
public:
    CameraMode mode() const { return mMode; }
    void setMode(CameraMode mode) { mMode = mode; }

    // Looks at the bounds' centre from the same direction and distance as CameraView::framing,
    // so a framed viewer and `penumbra-render --camera -1` see the same picture when given the
    // same bounds (framing's: exactWorldBounds). A cut.
    void frame(const Aabb& bounds, double aspect);
    // Takes over another camera's pose and field of view (a file camera), looking at the point
    // on its axis nearest to the bounds' centre. A cut.
    void takeOver(const CameraView& view, const Aabb& bounds);

    // Mouse input in pixels. Orbit turns around the target, look turns around the eye.
    void orbit(double dx, double dy);
    void look(double dx, double dy);
    void pan(double dx, double dy, double viewportHeight);
    void dolly(double steps); // positive: closer
    // Fly: `move` in camera axes (x right, y up, -z forward), scaled by the scene radius.
    void fly(const glm::dvec3& move, double seconds, const Aabb& bounds);

    double yfov() const { return mYfov; }
    void setYfov(double radians) { mYfov = radians; }
    double flySpeed() const { return mFlySpeed; }
    void setFlySpeed(double sceneRadiiPerSecond) { mFlySpeed = sceneRadiiPerSecond; }

    // The camera now, with the last committed frame as its previous pose (motion blur), or
    // previous == current after a cut.
    CameraView view(const Aabb& bounds) const;
    void commitFrame();
    // The next frame starts a new history (no blur from the jump).
    void cut() { mCut = true; }

    glm::dvec3 eye() const;
    glm::dvec3 target() const { return mTarget; }

private:
    glm::dvec3 towardsEye() const; // unit vector from the target to the eye
    glm::dmat4 world() const;

    CameraMode mMode = CameraMode::Orbit;
    glm::dvec3 mTarget{0.0};
    double mDistance = 5.0;
    double mYaw = 0.0;   // around +Y, 0: eye on +Z of the target
    double mPitch = 0.0; // above the target's horizon, radians
    double mYfov = 0.8;  // CameraView::framing's
    double mFlySpeed = 0.5;
    glm::dmat4 mCommitted{1.0};
    bool mCut = true;
};

} // namespace penumbra
