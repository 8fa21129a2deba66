#include "CatmullRomSpline.h"

#include <algorithm>
#include <cmath>

namespace penumbra {

namespace {

// Below this knot spacing (sqrt of a distance) a segment counts as a hold: the camera stops.
constexpr double kHoldSpacing = 1e-9;

} // namespace

CatmullRomSpline::CatmullRomSpline(std::vector<double> times, std::vector<glm::dvec3> points,
                                   Ends ends)
    : mTimes(std::move(times)), mPoints(std::move(points)), mTangents(mPoints.size()) {
    const size_t n = mPoints.size();
    for (size_t i = 0; i < n; ++i) {
        // Neighbours and the time gaps to them; open ends mirror the inner neighbour.
        glm::dvec3 prev, next;
        double hPrev, hNext;
        const bool closed = ends == Ends::Closed;
        if (i > 0) {
            prev = mPoints[i - 1], hPrev = mTimes[i] - mTimes[i - 1];
        } else if (closed) {
            prev = mPoints[n - 2], hPrev = mTimes[n - 1] - mTimes[n - 2];
        } else {
            prev = 2.0 * mPoints[0] - mPoints[1], hPrev = mTimes[1] - mTimes[0];
        }
        if (i + 1 < n) {
            next = mPoints[i + 1], hNext = mTimes[i + 1] - mTimes[i];
        } else if (closed) {
            next = mPoints[1], hNext = mTimes[1] - mTimes[0];
        } else {
            next = 2.0 * mPoints[n - 1] - mPoints[n - 2], hNext = hPrev;
        }
        const glm::dvec3 p = mPoints[i];
        const double d0 = std::sqrt(glm::length(p - prev)); // centripetal knot spacing
        const double d1 = std::sqrt(glm::length(next - p));
        if (d0 < kHoldSpacing || d1 < kHoldSpacing) {
            mTangents[i] = glm::dvec3(0.0); // a hold next to this key: do not overshoot it
            continue;
        }
        // dP/dtau of the Barry-Goldman curve at this key, then tau per second: the average knot
        // rate of the two segments, so both share one tangent in time (C1 in u).
        const glm::dvec3 dPdTau = (p - prev) / d0 - (next - prev) / (d0 + d1) + (next - p) / d1;
        const double tauPerU = (d0 + d1) / (hPrev + hNext);
        mTangents[i] = dPdTau * tauPerU;
    }
    if (ends == Ends::Closed && n > 1)
        mTangents[n - 1] = mTangents[0];
}

size_t CatmullRomSpline::segmentAt(double u) const {
    if (mTimes.size() < 2)
        return 0;
    const auto it = std::upper_bound(mTimes.begin(), mTimes.end(), u);
    const size_t index = size_t(std::max<std::ptrdiff_t>(it - mTimes.begin(), 1)) - 1;
    return std::min(index, mTimes.size() - 2);
}

glm::dvec3 CatmullRomSpline::value(double u) const {
    if (mPoints.empty())
        return glm::dvec3(0.0);
    if (mPoints.size() == 1)
        return mPoints[0];
    const size_t i = segmentAt(u);
    const double h = mTimes[i + 1] - mTimes[i];
    const double s = std::clamp((u - mTimes[i]) / h, 0.0, 1.0);
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * mPoints[i] + (s3 - 2 * s2 + s) * h * mTangents[i] +
           (-2 * s3 + 3 * s2) * mPoints[i + 1] + (s3 - s2) * h * mTangents[i + 1];
}

glm::dvec3 CatmullRomSpline::derivative(double u) const {
    if (mPoints.size() < 2)
        return glm::dvec3(0.0);
    const size_t i = segmentAt(u);
    const double h = mTimes[i + 1] - mTimes[i];
    const double s = std::clamp((u - mTimes[i]) / h, 0.0, 1.0);
    const double s2 = s * s;
    const glm::dvec3 dPds =
        (6 * s2 - 6 * s) * mPoints[i] + (3 * s2 - 4 * s + 1) * h * mTangents[i] +
        (-6 * s2 + 6 * s) * mPoints[i + 1] + (3 * s2 - 2 * s) * h * mTangents[i + 1];
    return dPds / h;
}

} // namespace penumbra
