#include "CameraPath.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace penumbra {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Arc-length table steps per segment; with Gauss-Legendre per step and Newton inside a step
// the inversion is exact to ~1e-9 of the length, far below the 1% the tests ask.
constexpr int kTableStepsPerSegment = 64;

bool finite(glm::dvec3 v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string vec(glm::dvec3 v) {
    std::ostringstream out;
    out << "(" << v.x << ", " << v.y << ", " << v.z << ")";
    return out.str();
}

} // namespace

glm::dmat4 CameraPose::worldMatrix() const {
    return glm::translate(glm::dmat4(1.0), position) * glm::mat4_cast(orientation);
}

std::optional<glm::dquat> lookAtOrientation(glm::dvec3 position, glm::dvec3 target, glm::dvec3 up) {
    const glm::dvec3 toTarget = target - position;
    if (glm::length(toTarget) < 1e-12 || glm::length(up) < 1e-12)
        return std::nullopt;
    const glm::dvec3 forward = glm::normalize(toTarget);
    const glm::dvec3 side = glm::cross(forward, glm::normalize(up));
    if (glm::length(side) < 1e-9)
        return std::nullopt;
    const glm::dvec3 right = glm::normalize(side);
    const glm::dvec3 trueUp = glm::cross(right, forward);
    // Camera axes in world space as the rotation's columns: +X right, +Y up, -Z forward.
    const glm::dmat3 basis(right, trueUp, -forward);
    return glm::normalize(glm::quat_cast(basis));
}

CameraKeyframe keyframeFromWorldMatrix(double time, const glm::dmat4& cameraToWorld, double yfov) {
    CameraKeyframe key;
    key.time = time;
    key.position = glm::dvec3(cameraToWorld[3]);
    glm::dmat3 rotation(cameraToWorld);
    for (int c = 0; c < 3; ++c)
        rotation[c] = glm::normalize(rotation[c]);
    key.orientation = glm::normalize(glm::quat_cast(rotation));
    key.yfov = yfov;
    return key;
}

namespace {

// Checks the keys and options CameraPath::create() is given and resolves each key's
// orientation (from its look-at target, or its rotation normalised); "" or the problem.
[[nodiscard]] std::string prepareKeyframes(std::vector<CameraKeyframe>& keys,
                                           const CameraPathOptions& options) {
    if (keys.size() < 2)
        return "a camera path needs at least 2 keyframes, got " + std::to_string(keys.size());
    for (size_t i = 0; i < keys.size(); ++i) {
        CameraKeyframe& key = keys[i];
        const std::string where = "keyframe " + std::to_string(i) + ": ";
        if (!std::isfinite(key.time))
            return where + "time is not a finite number";
        if (i > 0 && !(key.time > keys[i - 1].time))
            return where + "time " + std::to_string(key.time) + " is not after keyframe " +
                   std::to_string(i - 1) + "'s " + std::to_string(keys[i - 1].time);
        if (!finite(key.position))
            return where + "position is not finite";
        if (!(key.yfov > 0.0 && key.yfov < kPi))
            return where + "yfov " + std::to_string(key.yfov) + " is outside (0, pi) radians";
        if (key.target) {
            std::optional<glm::dquat> q = lookAtOrientation(key.position, *key.target, key.up);
            if (!q)
                return where + "target " + vec(*key.target) +
                       " coincides with the position or lies along up " + vec(key.up);
            key.orientation = *q;
        } else {
            if (options.orientation == OrientationBlend::LookAt)
                return where + "orientation \"look-at\" needs a target on every keyframe";
            const double norm = glm::length(key.orientation);
            if (!(norm > 1e-6) || !std::isfinite(norm))
                return where + "rotation is not a non-zero quaternion";
            key.orientation /= norm;
        }
    }
    const double duration = keys.back().time - keys.front().time;
    if (options.easeIn < 0.0 || options.easeOut < 0.0 ||
        options.easeIn + options.easeOut > duration + 1e-12)
        return "easeIn " + std::to_string(options.easeIn) + " + easeOut " +
               std::to_string(options.easeOut) + " must be >= 0 and fit the duration " +
               std::to_string(duration);
    if (options.znear && !(*options.znear > 0.0))
        return "znear " + std::to_string(*options.znear) + " must be > 0";
    if (options.zfar && !(*options.zfar > options.znear.value_or(0.0)))
        return "zfar " + std::to_string(*options.zfar) +
               (options.znear ? " must be > znear " + std::to_string(*options.znear)
                              : std::string(" must be > 0"));
    if (options.ends == PathEnds::Loop) {
        const CameraKeyframe& a = keys.front();
        const CameraKeyframe& b = keys.back();
        const double scale = std::max(1.0, glm::length(a.position));
        const bool samePosition = glm::length(a.position - b.position) <= 1e-6 * scale;
        const bool sameRotation = std::abs(glm::dot(a.orientation, b.orientation)) > 1.0 - 1e-9;
        const bool sameTarget =
            !a.target || !b.target || glm::length(*a.target - *b.target) <= 1e-6 * scale;
        if (!samePosition || !sameRotation || !sameTarget || std::abs(a.yfov - b.yfov) > 1e-9)
            return "keyframe " + std::to_string(keys.size() - 1) +
                   ": a looping path must end where it starts (the last keyframe repeats "
                   "the first's position, orientation or target, and yfov)";
    }
    return {};
}

} // namespace

std::optional<CameraPath> CameraPath::create(std::vector<CameraKeyframe> keys,
                                             CameraPathOptions options, std::string& error) {
    if (std::string problem = prepareKeyframes(keys, options); !problem.empty()) {
        error = std::move(problem);
        return std::nullopt;
    }
    CameraPath path;
    path.mOptions = options;
    const auto ends = options.ends == PathEnds::Loop ? CatmullRomSpline::Ends::Closed
                                                     : CatmullRomSpline::Ends::Open;
    std::vector<double> times;
    std::vector<glm::dvec3> positions, targets;
    for (const CameraKeyframe& key : keys) {
        times.push_back(key.time);
        positions.push_back(key.position);
        targets.push_back(key.target.value_or(key.position));
    }
    path.mPositions = CatmullRomSpline(times, positions, ends);
    if (options.orientation == OrientationBlend::LookAt)
        path.mTargets = CatmullRomSpline(times, targets, ends);

    // q and -q are the same rotation; flipping each key onto its predecessor's hemisphere makes
    // every segment's slerp (and squad) take the short way round.
    for (const CameraKeyframe& key : keys) {
        glm::dquat q = key.orientation;
        if (!path.mRotations.empty() && glm::dot(path.mRotations.back(), q) < 0.0)
            q = -q;
        path.mRotations.push_back(q);
    }
    const size_t n = path.mRotations.size();
    const bool closed = options.ends == PathEnds::Loop;
    for (size_t i = 0; i < n; ++i) {
        const glm::dquat q = path.mRotations[i];
        const bool atEnd = i == 0 || i + 1 == n;
        if (atEnd && !closed) {
            path.mSquadControls.push_back(q); // an open end: no curvature to continue
            continue;
        }
        glm::dquat prev = path.mRotations[i == 0 ? n - 2 : i - 1];
        glm::dquat next = path.mRotations[i + 1 == n ? 1 : i + 1];
        if (glm::dot(prev, q) < 0.0)
            prev = -prev;
        if (glm::dot(next, q) < 0.0)
            next = -next;
        path.mSquadControls.push_back(glm::normalize(glm::intermediate(prev, q, next)));
    }

    path.mKeys = std::move(keys);

    // The arc-length table over key time.
    path.mTableU.push_back(times.front());
    path.mTableLength.push_back(0.0);
    for (size_t i = 0; i + 1 < times.size(); ++i) {
        for (int step = 1; step <= kTableStepsPerSegment; ++step) {
            const double u0 = path.mTableU.back();
            const double u1 = times[i] + (times[i + 1] - times[i]) * step / kTableStepsPerSegment;
            path.mTableLength.push_back(path.mTableLength.back() + path.lengthBetween(u0, u1));
            path.mTableU.push_back(u1);
        }
    }
    path.mLength = path.mTableLength.back();
    return path;
}

double CameraPath::lengthBetween(double u0, double u1) const {
    // 5-point Gauss-Legendre: exact for the polynomial part, the square root of the speed is
    // smooth enough over 1/64 of a segment.
    static constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831,
                                    -0.9061798459386640, 0.9061798459386640};
    static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                    0.2369268850561891, 0.2369268850561891};
    const double half = 0.5 * (u1 - u0), mid = 0.5 * (u0 + u1);
    double sum = 0.0;
    for (int k = 0; k < 5; ++k)
        sum += w[k] * glm::length(mPositions.derivative(mid + half * x[k]));
    return sum * half;
}

double CameraPath::keyParameterAtLength(double length) const {
    const auto it = std::upper_bound(mTableLength.begin(), mTableLength.end(), length);
    if (it == mTableLength.begin())
        return mTableU.front();
    if (it == mTableLength.end())
        return mTableU.back();
    const size_t k = size_t(it - mTableLength.begin()) - 1;
    const double lo = mTableU[k], hi = mTableU[k + 1];
    const double target = length - mTableLength[k];
    const double stepLength = mTableLength[k + 1] - mTableLength[k];
    double u = lo + (hi - lo) * (stepLength > 0.0 ? target / stepLength : 0.0);
    // Newton on s(u) = target, kept inside the step (speed can be zero at holds).
    for (int iteration = 0; iteration < 4; ++iteration) {
        const double speed = glm::length(mPositions.derivative(u));
        if (speed < 1e-12)
            break;
        u = std::clamp(u - (lengthBetween(lo, u) - target) / speed, lo, hi);
    }
    return u;
}

double CameraPath::easedProgress(double p) const {
    const double d = duration();
    const double a = mOptions.easeIn / d, b = mOptions.easeOut / d;
    if (a <= 0.0 && b <= 0.0)
        return p;
    // Trapezoidal speed profile: ramps over a and b, constant vmax between, area 1.
    const double vmax = 1.0 / (1.0 - 0.5 * a - 0.5 * b);
    if (p < a)
        return vmax * p * p / (2.0 * a);
    if (p <= 1.0 - b)
        return vmax * (0.5 * a + (p - a));
    const double q = 1.0 - p;
    return 1.0 - vmax * q * q / (2.0 * b);
}

double CameraPath::keyParameter(double time) const {
    const double start = startTime(), d = duration();
    double local;
    if (mOptions.ends == PathEnds::Loop) {
        local = std::fmod(time - start, d);
        if (local < 0.0)
            local += d;
    } else {
        local = std::clamp(time - start, 0.0, d);
    }
    const double progress = std::clamp(easedProgress(local / d), 0.0, 1.0);
    if (mOptions.constantSpeed && mLength > 0.0)
        return keyParameterAtLength(progress * mLength);
    return start + progress * d;
}

glm::dquat CameraPath::orientationAt(double u) const {
    const size_t i = mPositions.segmentAt(u);
    const double h = mKeys[i + 1].time - mKeys[i].time;
    const double s = std::clamp((u - mKeys[i].time) / h, 0.0, 1.0);
    if (mOptions.orientation == OrientationBlend::LookAt) {
        const glm::dvec3 up = glm::mix(mKeys[i].up, mKeys[i + 1].up, s);
        if (auto q = lookAtOrientation(mPositions.value(u), mTargets.value(u), up))
            return *q;
        // The target spline passed through the camera: fall back to the keys' orientations.
    }
    if (mOptions.orientation == OrientationBlend::Squad)
        return glm::normalize(glm::squad(mRotations[i], mRotations[i + 1], mSquadControls[i],
                                         mSquadControls[i + 1], s));
    return glm::normalize(glm::slerp(mRotations[i], mRotations[i + 1], s));
}

CameraPose CameraPath::sample(double time) const {
    const double u = keyParameter(time);
    const size_t i = mPositions.segmentAt(u);
    const double h = mKeys[i + 1].time - mKeys[i].time;
    const double s = std::clamp((u - mKeys[i].time) / h, 0.0, 1.0);
    CameraPose pose;
    pose.position = mPositions.value(u);
    pose.orientation = orientationAt(u);
    pose.yfov = mKeys[i].yfov + (mKeys[i + 1].yfov - mKeys[i].yfov) * s;
    return pose;
}

} // namespace penumbra
