#pragma once
// A C1 position spline through keys at given times: cubic Hermite segments whose tangents are
// the centripetal Catmull-Rom ones (alpha = 0.5, Barry-Goldman), so the curve does not overshoot
// or form cusps at unevenly spaced keys, and whose tangents are shared by the two segments at a
// key, so the velocity is continuous in time (not just the direction).
//
//     CatmullRomSpline spline({0.0, 1.0, 2.0}, {a, b, c}, CatmullRomSpline::Ends::Open);
//     glm::dvec3 p = spline.value(0.5), v = spline.derivative(0.5); // v in units per second
//
// Open ends reflect the neighbour key (the first and last segments start and end at the speed
// of the straight line to their neighbour). Closed splines treat the last key as the first
// again, so the tangent there wraps round.

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace penumbra {

class CatmullRomSpline {
public:
    enum class Ends { Open, Closed };

    CatmullRomSpline() = default;
    // times strictly increasing, points.size() == times.size() >= 2; Closed needs
    // points.back() == points.front() (the caller checks).
    CatmullRomSpline(std::vector<double> times, std::vector<glm::dvec3> points, Ends ends);

    // u is clamped to [times.front(), times.back()].
    glm::dvec3 value(double u) const;
    glm::dvec3 derivative(double u) const; // d value / du
    size_t segmentAt(double u) const;      // the segment index i with times[i] <= u

    const std::vector<double>& times() const { return mTimes; }

private:
    std::vector<double> mTimes;
    std::vector<glm::dvec3> mPoints;
    std::vector<glm::dvec3> mTangents; // per unit of u, shared by both segments at a key
};

} // namespace penumbra
