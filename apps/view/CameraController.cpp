#include "CameraController.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {

namespace {

constexpr double kRadiansPerPixel = 0.005;
constexpr double kPitchLimit = 1.55; // just short of straight up/down, where lookAt degenerates

double boundsRadius(const Aabb& bounds) {
    return bounds.empty() ? 1.0 : std::max(glm::length(bounds.size()) * 0.5, 1e-6);
}

glm::dvec3 boundsCenter(const Aabb& bounds) {
    return bounds.empty() ? glm::dvec3(0.0) : bounds.center();
}

} // namespace

glm::dvec3 CameraController::towardsEye() const {
    return {std::cos(mPitch) * std::sin(mYaw), std::sin(mPitch), std::cos(mPitch) * std::cos(mYaw)};
}

glm::dvec3 CameraController::eye() const {
    return mTarget + towardsEye() * mDistance;
}

glm::dmat4 CameraController::world() const {
    return glm::inverse(glm::lookAt(eye(), mTarget, glm::dvec3(0.0, 1.0, 0.0)));
}

void CameraController::frame(const Aabb& bounds, double aspect) {
    // The same numbers as CameraView::framing (render/core/CameraView.cpp).
    const glm::dvec3 direction = glm::normalize(glm::dvec3(0.6, 0.5, 1.0));
    const double radius = boundsRadius(bounds);
    const double halfY = mYfov * 0.5;
    const double halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-6));
    mTarget = bounds.empty() ? glm::dvec3(0.0) : bounds.center();
    mDistance = radius / std::sin(std::min(halfX, halfY)) * 1.05;
    mYaw = std::atan2(direction.x, direction.z);
    mPitch = std::asin(direction.y);
    cut();
}

void CameraController::takeOver(const CameraView& view, const Aabb& bounds) {
    const glm::dvec3 position = view.position();
    const glm::dvec3 forward = glm::normalize(-glm::dvec3(view.world[2]));
    const double radius = boundsRadius(bounds);
    mDistance = std::max(glm::dot(boundsCenter(bounds) - position, forward), radius * 0.1);
    mTarget = position + forward * mDistance;
    mYaw = std::atan2(-forward.x, -forward.z);
    mPitch = std::clamp(std::asin(std::clamp(-forward.y, -1.0, 1.0)), -kPitchLimit, kPitchLimit);
    if (view.camera.type == Camera::Type::Perspective)
        mYfov = view.camera.yfov;
    cut();
}

void CameraController::orbit(double dx, double dy) {
    mYaw -= dx * kRadiansPerPixel;
    mPitch = std::clamp(mPitch + dy * kRadiansPerPixel, -kPitchLimit, kPitchLimit);
}

void CameraController::look(double dx, double dy) {
    const glm::dvec3 position = eye();
    mYaw -= dx * kRadiansPerPixel;
    mPitch = std::clamp(mPitch - dy * kRadiansPerPixel, -kPitchLimit, kPitchLimit);
    mTarget = position - towardsEye() * mDistance;
}

void CameraController::pan(double dx, double dy, double viewportHeight) {
    // One pixel moves the target by one pixel's size at the target's depth.
    const double pixel = 2.0 * mDistance * std::tan(mYfov * 0.5) / std::max(viewportHeight, 1.0);
    const glm::dmat4 camera = world();
    mTarget += (-dx * glm::dvec3(camera[0]) + dy * glm::dvec3(camera[1])) * pixel;
}

void CameraController::dolly(double steps) {
    mDistance = std::max(mDistance * std::pow(0.9, steps), 1e-6);
}

void CameraController::fly(const glm::dvec3& move, double seconds, const Aabb& bounds) {
    const glm::dmat4 camera = world();
    const glm::dvec3 step = glm::dvec3(camera * glm::dvec4(move, 0.0));
    mTarget += step * (mFlySpeed * boundsRadius(bounds) * seconds);
}

CameraView CameraController::view(const Aabb& bounds) const {
    CameraView view;
    view.world = world();
    view.previousWorld = mCut ? view.world : mCommitted;
    view.camera.type = Camera::Type::Perspective;
    view.camera.yfov = mYfov;
    // As CameraView::framing: the planes enclose the bounding sphere seen from the eye, with a
    // near plane no closer than 1/1000 of the far one (inside the bounds, in fly mode).
    const double radius = boundsRadius(bounds);
    const double distance = glm::length(eye() - boundsCenter(bounds));
    view.camera.zfar = distance + radius * 1.5;
    view.camera.znear = std::max(distance - radius * 1.5, std::max(distance, radius) * 1e-3);
    return view;
}

void CameraController::commitFrame() {
    mCommitted = world();
    mCut = false;
}

} // namespace penumbra
