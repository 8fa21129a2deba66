// Sampler interpolation against values worked out by hand (glTF 2.0 Appendix C).

#include "scenegraph/Animation.h"
#include "scenegraph/Scene.h"

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include <array>

using namespace penumbra;

namespace {
AnimationSampler vec3Sampler(Interpolation mode, std::vector<float> times, std::vector<float> v) {
    AnimationSampler s;
    s.interpolation = mode;
    s.components = 3;
    s.times = std::move(times);
    s.values = std::move(v);
    return s;
}
AnimationSampler rotationSampler(std::vector<glm::dquat> keys, Interpolation mode) {
    AnimationSampler s;
    s.interpolation = mode;
    s.components = 4;
    for (size_t i = 0; i < keys.size(); ++i) {
        s.times.push_back(float(i));
        const auto& q = keys[i];
        s.values.insert(s.values.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    return s;
}
double angleAboutZ(const glm::dquat& q) {
    return 2.0 * std::atan2(q.z, q.w);
}
} // namespace

TEST_CASE("LINEAR: lerp between keys, clamped outside them") {
    const auto s = vec3Sampler(Interpolation::Linear, {0, 2}, {0, 0, 0, 4, 2, 0});
    CHECK(s.sampleVec3(0.5) == glm::dvec3(1, 0.5, 0));
    CHECK(s.sampleVec3(-1) == glm::dvec3(0, 0, 0));
    CHECK(s.sampleVec3(2) == glm::dvec3(4, 2, 0));
    CHECK(s.sampleVec3(1e6) == glm::dvec3(4, 2, 0));
}

TEST_CASE("STEP: holds the previous key, switches exactly at the key time") {
    const auto s = vec3Sampler(Interpolation::Step, {0, 1, 2}, {1, 0, 0, 2, 0, 0, 3, 0, 0});
    CHECK(s.sampleVec3(0.999).x == 1.0);
    CHECK(s.sampleVec3(1.0).x == 2.0);
    CHECK(s.sampleVec3(1.5).x == 2.0);
    CHECK(s.sampleVec3(10.0).x == 3.0);
}

TEST_CASE("CUBICSPLINE: tangents scaled by the key interval (checked through the Bezier form)") {
    // Keys at 0 and 2 s, values 0 and 1, out-tangent of key 0 = 1 / s, in-tangent of key 1 = 0.
    // Layout per key: in-tangent, value, out-tangent.
    AnimationSampler s;
    s.interpolation = Interpolation::CubicSpline;
    s.components = 1;
    s.times = {0, 2};
    s.values = {0, 0, 1, /* key 1 */ 0, 1, 0};
    // Bezier control points: P0 = 0, P1 = p0 + dt*m0/3 = 2/3, P2 = p1 - dt*m1/3 = 1, P3 = 1.
    auto bezier = [](double u) {
        const double p0 = 0, p1 = 2.0 / 3.0, p2 = 1, p3 = 1, v = 1 - u;
        return v * v * v * p0 + 3 * v * v * u * p1 + 3 * v * u * u * p2 + u * u * u * p3;
    };
    for (double t : {0.25, 0.5, 1.0, 1.5, 1.9}) {
        std::array<float, 1> out{};
        s.sample(t, out);
        CHECK(out[0] == doctest::Approx(bezier(t / 2.0)).epsilon(1e-6));
    }
    std::array<float, 1> mid{};
    s.sample(1.0, mid);
    CHECK(mid[0] == doctest::Approx(0.75));
}

TEST_CASE("rotations: slerp on the shortest path, q and -q are the same key") {
    const glm::dquat a(1, 0, 0, 0);
    const glm::dquat b = glm::angleAxis(glm::half_pi<double>(), glm::dvec3(0, 0, 1));
    const auto s = rotationSampler({a, b}, Interpolation::Linear);
    CHECK(angleAboutZ(s.sampleRotation(0.5)) == doctest::Approx(glm::quarter_pi<double>()));
    // The same end orientation stored as -b: a naive lerp/slerp would turn the long way
    // round (through 135 degrees the other way); the shortest path still passes 45 degrees.
    const auto flipped = rotationSampler({a, -b}, Interpolation::Linear);
    const glm::dquat mid = flipped.sampleRotation(0.5);
    const double angle = angleAboutZ(mid.w < 0 ? -mid : mid);
    CHECK(angle == doctest::Approx(glm::quarter_pi<double>()));
    CHECK(glm::length(mid) == doctest::Approx(1.0));
}

TEST_CASE("rotations: non-unit keys and cubic results come back normalised") {
    const glm::dquat a(2, 0, 0, 0); // identity, twice unit length
    const glm::dquat b = glm::angleAxis(1.0, glm::dvec3(0, 0, 1)) * 3.0;
    const auto s = rotationSampler({a, b}, Interpolation::Linear);
    CHECK(glm::length(s.sampleRotation(0.3)) == doctest::Approx(1.0));
    CHECK(angleAboutZ(s.sampleRotation(1.0)) == doctest::Approx(1.0));

    AnimationSampler cubic;
    cubic.interpolation = Interpolation::CubicSpline;
    cubic.components = 4;
    cubic.times = {0, 1};
    cubic.values = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,  // key 0: tangents 0, value identity
                    0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}; // key 1: 180 degrees about z
    const glm::dquat q = cubic.sampleRotation(0.5);
    CHECK(glm::length(q) == doctest::Approx(1.0));
    CHECK(angleAboutZ(q) == doctest::Approx(glm::half_pi<double>()));
}

TEST_CASE("Scene::update applies channels to nodes and tracks the previous frame") {
    Scene scene;
    const NodeId n = scene.addNode({});
    REQUIRE(scene.finalize() == "");
    Animation anim;
    anim.samplers.push_back(vec3Sampler(Interpolation::Linear, {0, 1}, {0, 0, 0, 10, 0, 0}));
    anim.channels.push_back({0, n, AnimationPath::Translation});
    scene.animations.push_back(anim);
    CHECK(scene.animations[0].duration() == 1.0);
    scene.update(0.25);
    CHECK(scene.worldMatrix(n)[3].x == doctest::Approx(2.5));
    CHECK(scene.previousWorldMatrix(n)[3].x == doctest::Approx(2.5)); // first frame
    scene.update(0.5);
    CHECK(scene.worldMatrix(n)[3].x == doctest::Approx(5.0));
    CHECK(scene.previousWorldMatrix(n)[3].x == doctest::Approx(2.5));
    scene.setPlayingAnimations({});
    scene.update(0.75); // nothing plays: the node stays, its velocity becomes zero
    CHECK(scene.worldMatrix(n)[3].x == doctest::Approx(5.0));
    CHECK(scene.previousWorldMatrix(n)[3].x == doctest::Approx(5.0));
}
