// Animation and scene-history extremes (docs/stability.md): keys sharing a time, times far
// beyond the keys, 1e6-second durations, q / -q and non-unit rotation keys across many
// intervals, camera and node history across cuts and nodes that appear.

#include "scenegraph/Animation.h"
#include "scenegraph/Scene.h"

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

using namespace penumbra;

namespace {
AnimationSampler linear(std::vector<float> times, std::vector<float> values, uint32_t components) {
    AnimationSampler s;
    s.times = std::move(times);
    s.values = std::move(values);
    s.components = components;
    return s;
}
bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
} // namespace

TEST_CASE("animation: two keys at the same time step without dividing by zero") {
    for (Interpolation mode : {Interpolation::Step, Interpolation::Linear}) {
        AnimationSampler s = linear({0, 1, 1, 2}, {0, 0, 0, 1, 0, 0, 5, 0, 0, 6, 0, 0}, 3);
        s.interpolation = mode;
        CHECK(finite(s.sampleVec3(1.0)));
        CHECK(s.sampleVec3(1.0).x == 5.0); // the later key of the pair holds from its time on
        CHECK(s.sampleVec3(1.5).x == (mode == Interpolation::Step ? 5.0 : 5.5));
        CHECK(s.sampleVec3(0.5).x == (mode == Interpolation::Step ? 0.0 : 0.5));
    }
    AnimationSampler only = linear({3, 3}, {1, 2, 3, 4, 5, 6}, 3);
    CHECK(only.sampleVec3(3.0) == glm::dvec3(1, 2, 3));
    CHECK(only.sampleVec3(4.0) == glm::dvec3(4, 5, 6));
    AnimationSampler cubic;
    cubic.interpolation = Interpolation::CubicSpline;
    cubic.components = 1;
    cubic.times = {0, 0, 1};
    cubic.values = {0, 1, 0, 0, 2, 0, 0, 3, 0};
    std::array<float, 1> out{};
    cubic.sample(0.0, out);
    CHECK(out[0] == 1.0f); // at the first time: the first key
    cubic.sample(0.5, out);
    CHECK(out[0] == 2.5f);
}

TEST_CASE("animation: times far beyond the keys (and non-finite times) clamp") {
    AnimationSampler s = linear({0, 2}, {0, 0, 0, 4, 2, 0}, 3);
    for (double t : {1e9, 1e300, std::numeric_limits<double>::infinity()})
        CHECK(s.sampleVec3(t) == glm::dvec3(4, 2, 0));
    for (double t : {-1e300, -std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()})
        CHECK(s.sampleVec3(t) == glm::dvec3(0, 0, 0));
    AnimationSampler r = linear({0, 1}, {0, 0, 0, 1, 0, 0, 1, 0}, 4);
    const glm::dquat q = r.sampleRotation(1e300);
    CHECK(q.z == doctest::Approx(1.0));
}

TEST_CASE("animation: 1e6-second durations sample every key exactly and interpolate in double") {
    // Keys at 0, 1e6 - 1, 1e6 (floats hold these exactly); time is a double, so 1e6 - 0.5 lies
    // halfway (a float time would round it to 1e6 - 0.5 only by luck and 1e6 - 0.3 to 0.3125).
    AnimationSampler s = linear({0.0f, 999999.0f, 1e6f}, {0, 0, 0, 10, 0, 0, 20, 0, 0}, 3);
    CHECK(s.sampleVec3(0.0).x == 0.0);
    CHECK(s.sampleVec3(999999.0).x == 10.0);
    CHECK(s.sampleVec3(1e6).x == 20.0);
    CHECK(s.sampleVec3(999999.5).x == 15.0);
    CHECK(s.sampleVec3(999999.7).x == doctest::Approx(17.0).epsilon(1e-6));
    // A clock accumulated in double, frame by frame at 60 fps, reaches 1e6 s; one accumulated
    // in float stops at 2^19 s, where 1/60 is less than half a float step.
    double clock = 0.0;
    float floatClock = 0.0f;
    for (int frame = 0; frame < 60'000'000; ++frame) {
        clock += 1.0 / 60.0;
        floatClock += 1.0f / 60.0f;
    }
    CHECK(std::abs(clock - 1e6) < 1e-2);
    CHECK(floatClock == 524288.0f); // why every clock stays double
    CHECK(s.sampleVec3(std::min(clock, 1e6)).x == doctest::Approx(20.0).epsilon(1e-6));
}

TEST_CASE("animation: q and -q on every other key, non-unit keys, turn the short way") {
    // 100 keys, each 0.1 rad further about y, alternately negated and scaled by 0.5 / 3.
    AnimationSampler s;
    s.components = 4;
    for (int k = 0; k < 100; ++k) {
        glm::dquat q = glm::angleAxis(0.1 * k, glm::dvec3(0, 1, 0));
        q = q * (k % 2 ? -0.5 : 3.0);
        s.times.push_back(float(k));
        s.values.insert(s.values.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    for (double t = 0.0; t < 99.0; t += 0.37) {
        const glm::dquat q = s.sampleRotation(t);
        CHECK(glm::length(q) == doctest::Approx(1.0));
        // The same rotation as angleAxis(0.1 t) up to sign.
        const glm::dquat expected = glm::angleAxis(0.1 * t, glm::dvec3(0, 1, 0));
        CHECK(std::abs(glm::dot(q, expected)) == doctest::Approx(1.0).epsilon(1e-6));
    }
}

TEST_CASE("scene history: a node added to the active scene starts with previous = current") {
    Scene scene;
    Node moving;
    const NodeId mover = scene.addNode(moving);
    REQUIRE(scene.finalize() == "");
    scene.update(0.0);
    Transform trs;
    trs.translation = glm::dvec3(1, 0, 0);
    scene.setTransform(mover, trs);
    Node added;
    added.trs.translation = glm::dvec3(0, 7, 0);
    const NodeId late = scene.addNode(added);
    scene.sceneRoots[0].roots.push_back(late);
    REQUIRE(scene.finalize() == "");
    scene.update(1.0);
    CHECK(scene.previousWorldMatrix(late) == scene.worldMatrix(late)); // not the identity
    CHECK(scene.previousWorldMatrix(mover)[3].x == 0.0);               // kept its history
    CHECK(scene.worldMatrix(mover)[3].x == 1.0);

    // A node that leaves the active scene and comes back: no history from before.
    SceneRoots other{"other", {}};
    Node lone;
    const NodeId third = scene.addNode(lone);
    other.roots.push_back(third);
    scene.sceneRoots.push_back(other);
    REQUIRE(scene.finalize() == "");
    REQUIRE(scene.setActiveScene(1) == "");
    scene.update(2.0);
    trs.translation = glm::dvec3(5, 0, 0);
    scene.setTransform(mover, trs); // moved while not active
    REQUIRE(scene.setActiveScene(0) == "");
    scene.update(3.0);
    CHECK(scene.previousWorldMatrix(mover) == scene.worldMatrix(mover));
}

TEST_CASE("scene history: cameras one update ago, reset by a cut") {
    Scene scene;
    scene.cameras.push_back(Camera{});
    Node node;
    node.camera = CameraId{0u};
    scene.addNode(node);
    REQUIRE(scene.finalize() == "");
    scene.update(0.0);
    CHECK(scene.previousCamera(CameraId{0u}).yfov == scene.cameras[0].yfov);
    scene.cameras[0].yfov = 1.2;
    scene.update(1.0);
    CHECK(scene.previousCamera(CameraId{0u}).yfov == doctest::Approx(0.8));
    scene.update(2.0);
    CHECK(scene.previousCamera(CameraId{0u}).yfov == doctest::Approx(1.2));
    scene.cameras[0].yfov = 0.5;
    scene.resetHistory();
    scene.update(3.0);
    CHECK(scene.previousCamera(CameraId{0u}).yfov == doctest::Approx(0.5));
}
