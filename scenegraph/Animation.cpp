#include "Animation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace penumbra {
namespace {

// Where key i's value (or tangent) starts in the flat value array.
struct KeyLayout {
    uint32_t components;
    bool cubic;
    size_t value(size_t key) const { return key * stride() + (cubic ? components : 0); }
    size_t inTangent(size_t key) const { return key * stride(); }
    size_t outTangent(size_t key) const { return key * stride() + 2 * components; }
    size_t stride() const { return cubic ? 3 * components : components; }
};

// The key interval holding t: times[k] <= t < times[k + 1], with u in [0, 1) inside it.
struct Bracket {
    size_t k = 0;
    double u = 0.0;
    double dt = 0.0;
    bool clamped = true; // t outside the keys (or one key): use key k's value as is
};

Bracket findBracket(const std::vector<float>& times, double t) {
    Bracket b;
    if (times.size() < 2 || !(t > times.front())) // also catches NaN t
        return b;
    if (t >= times.back()) {
        b.k = times.size() - 1;
        return b;
    }
    const auto upper = std::upper_bound(times.begin(), times.end(), t,
                                        [](double v, float key) { return v < double(key); });
    b.k = size_t(upper - times.begin()) - 1;
    b.dt = double(times[b.k + 1]) - double(times[b.k]);
    b.u = b.dt > 0.0 ? (t - double(times[b.k])) / b.dt : 0.0;
    b.clamped = false;
    return b;
}

glm::dquat quatAt(const std::vector<float>& values, size_t offset) {
    // glTF stores x, y, z, w; glm's constructor takes w first.
    return glm::dquat(values[offset + 3], values[offset], values[offset + 1], values[offset + 2]);
}

glm::dquat normalizedOrIdentity(const glm::dquat& q) {
    const double len = glm::length(q);
    if (!(len > 1e-12) || !std::isfinite(len))
        return glm::dquat(1.0, 0.0, 0.0, 0.0);
    return q / len;
}

// Spherical interpolation along the shorter arc: q and -q are the same rotation, so when the
// keys lie in opposite hemispheres one is negated first.
glm::dquat slerpShortest(glm::dquat a, glm::dquat b, double u) {
    a = normalizedOrIdentity(a);
    b = normalizedOrIdentity(b);
    double cosTheta = glm::dot(a, b);
    if (cosTheta < 0.0) {
        b = -b;
        cosTheta = -cosTheta;
    }
    if (cosTheta > 1.0 - 1e-9) // nearly equal: lerp avoids dividing by sin(theta) ~ 0
        return normalizedOrIdentity(a * (1.0 - u) + b * u);
    const double theta = std::acos(cosTheta);
    const double sinTheta = std::sin(theta);
    const double wa = std::sin((1.0 - u) * theta) / sinTheta;
    const double wb = std::sin(u * theta) / sinTheta;
    return normalizedOrIdentity(a * wa + b * wb);
}

} // namespace

void AnimationSampler::sample(double t, std::span<float> out) const {
    const KeyLayout layout{components, interpolation == Interpolation::CubicSpline};
    const Bracket b = findBracket(times, t);
    const size_t n = std::min<size_t>(components, out.size());
    if (times.empty()) {
        std::fill(out.begin(), out.begin() + n, 0.0f);
        return;
    }
    if (b.clamped || interpolation == Interpolation::Step) {
        const size_t v = layout.value(b.k);
        for (size_t c = 0; c < n; ++c)
            out[c] = values[v + c];
        return;
    }
    const size_t v0 = layout.value(b.k);
    const size_t v1 = layout.value(b.k + 1);
    const double u = b.u;
    if (interpolation == Interpolation::Linear) {
        for (size_t c = 0; c < n; ++c)
            out[c] = float(values[v0 + c] * (1.0 - u) + values[v1 + c] * u);
        return;
    }
    // Cubic Hermite (glTF 2.0 Appendix C): tangents are stored per second, so they are scaled
    // by the key interval dt.
    const double u2 = u * u;
    const double u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1;
    const double h10 = u3 - 2 * u2 + u;
    const double h01 = -2 * u3 + 3 * u2;
    const double h11 = u3 - u2;
    const size_t b0 = layout.outTangent(b.k);
    const size_t a1 = layout.inTangent(b.k + 1);
    for (size_t c = 0; c < n; ++c) {
        out[c] = float(h00 * values[v0 + c] + h10 * b.dt * values[b0 + c] + h01 * values[v1 + c] +
                       h11 * b.dt * values[a1 + c]);
    }
}

glm::dvec3 AnimationSampler::sampleVec3(double t) const {
    std::array<float, 3> v{};
    sample(t, v);
    return {v[0], v[1], v[2]};
}

glm::dquat AnimationSampler::sampleRotation(double t) const {
    if (interpolation == Interpolation::Linear && !times.empty()) {
        const Bracket b = findBracket(times, t);
        if (!b.clamped)
            return slerpShortest(quatAt(values, b.k * 4), quatAt(values, (b.k + 1) * 4), b.u);
    }
    // STEP, CUBICSPLINE and clamped ends: component-wise, then normalised (the spec's rule
    // for cubic rotations; for a single key it only repairs non-unit data).
    std::array<float, 4> v{};
    sample(t, v);
    return normalizedOrIdentity(glm::dquat(v[3], v[0], v[1], v[2]));
}

bool sampleChannel(const Animation& animation, const AnimationChannel& channel, double time,
                   ChannelTarget target) {
    const AnimationSampler& sampler = animation.samplers[channel.sampler];
    if (channel.path == AnimationPath::Weights) {
        if (!target.weights)
            return false;
        target.weights->resize(sampler.components);
        sampler.sample(time, *target.weights);
        return true;
    }
    if (!target.trs)
        return false;
    switch (channel.path) {
    case AnimationPath::Translation:
        target.trs->translation = sampler.sampleVec3(time);
        break;
    case AnimationPath::Rotation:
        target.trs->rotation = sampler.sampleRotation(time);
        break;
    case AnimationPath::Scale:
        target.trs->scale = sampler.sampleVec3(time);
        break;
    case AnimationPath::Weights:
        break; // handled above
    }
    return true;
}

double Animation::startTime() const {
    double start = std::numeric_limits<double>::infinity();
    for (const auto& s : samplers)
        if (!s.times.empty())
            start = std::min(start, s.startTime());
    return std::isfinite(start) ? start : 0.0;
}

double Animation::endTime() const {
    double end = 0.0;
    for (const auto& s : samplers)
        end = std::max(end, s.endTime());
    return end;
}

} // namespace penumbra
