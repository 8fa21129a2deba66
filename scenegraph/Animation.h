#pragma once
// glTF animations: samplers (key times + values + interpolation) and channels that target a
// node's translation, rotation, scale or morph weights. Sampling follows glTF 2.0 Appendix C:
// STEP holds the previous key, LINEAR lerps (rotations: shortest-path slerp), CUBICSPLINE is a
// Hermite spline whose tangents are scaled by the key interval; times outside the keys clamp.

#include "Ids.h"
#include "Transform.h"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <span>
#include <string>
#include <vector>

namespace penumbra {

enum class Interpolation { Step, Linear, CubicSpline };
enum class AnimationPath { Translation, Rotation, Scale, Weights };

struct AnimationSampler {
    std::vector<float> times; // strictly increasing key times in seconds
    // Flat key values: per key `components` floats, or for CUBICSPLINE three groups per key
    // (in-tangent, value, out-tangent) as the spec lays them out.
    std::vector<float> values;
    uint32_t components = 3; // 3 (T, S), 4 (R, as x y z w) or the morph target count (weights)
    Interpolation interpolation = Interpolation::Linear;

    double startTime() const { return times.empty() ? 0.0 : times.front(); }
    double endTime() const { return times.empty() ? 0.0 : times.back(); }

    // Writes `components` floats for time t into out (out.size() >= components).
    void sample(double t, std::span<float> out) const;
    glm::dvec3 sampleVec3(double t) const;
    // Rotation keys as a unit quaternion (interpolated on the shortest path, normalised).
    glm::dquat sampleRotation(double t) const;
};

struct AnimationChannel {
    uint32_t sampler = 0;
    NodeId node;
    AnimationPath path = AnimationPath::Translation;
};

struct Animation {
    std::string name;
    std::vector<AnimationSampler> samplers;
    std::vector<AnimationChannel> channels;

    double startTime() const;
    double endTime() const;
    double duration() const { return endTime() - startTime(); }
};

// Where sampleChannel() writes: either part may be null, and a channel whose part is null is
// skipped.
struct ChannelTarget {
    Transform* trs = nullptr;              // translation, rotation and scale channels
    std::vector<float>* weights = nullptr; // weights channels
};

// The one place a channel is sampled (Scene::update() and Scene's evaluate* functions all come
// here): at `time`, a translation, rotation or scale channel replaces that part of *target.trs;
// a weights channel resizes *target.weights to the sampler's target count (no allocation when
// it already has that size) and fills it. Returns whether it wrote anything.
bool sampleChannel(const Animation& animation, const AnimationChannel& channel, double time,
                   ChannelTarget target);

} // namespace penumbra
