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

TEST_CASE("sampleChannel: each path and interpolation writes its part, hand-computed values") {
    Animation anim;
    // 0: LINEAR translation, keys (0,0,0) at 0 and (4,2,0) at 2.
    anim.samplers.push_back(vec3Sampler(Interpolation::Linear, {0, 2}, {0, 0, 0, 4, 2, 0}));
    // 1: STEP scale, keys (1,1,1) at 0 and (2,3,4) at 1.
    anim.samplers.push_back(vec3Sampler(Interpolation::Step, {0, 1}, {1, 1, 1, 2, 3, 4}));
    // 2: LINEAR rotation from identity to 90 degrees about z.
    anim.samplers.push_back(rotationSampler(
        {glm::dquat(1, 0, 0, 0), glm::angleAxis(glm::half_pi<double>(), glm::dvec3(0, 0, 1))},
        Interpolation::Linear));
    // 3: CUBICSPLINE weights of two targets over [0, 2]; per key in-tangent, value, out-tangent.
    AnimationSampler weights;
    weights.interpolation = Interpolation::CubicSpline;
    weights.components = 2;
    weights.times = {0, 2};
    weights.values = {0, 0, 0, 0, 1, 0,  // key 0: value (0, 0), out-tangent (1, 0)
                      0, 0, 1, 2, 0, 0}; // key 1: value (1, 2)
    anim.samplers.push_back(weights);
    // 4: CUBICSPLINE translation over [0, 1]: value (0,0,0) out (3,0,0), then value (1,0,0).
    anim.samplers.push_back(vec3Sampler(Interpolation::CubicSpline, {0, 1},
                                        {0, 0, 0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0}));
    const NodeId n{0u};
    anim.channels = {{0, n, AnimationPath::Translation},
                     {1, n, AnimationPath::Scale},
                     {2, n, AnimationPath::Rotation},
                     {3, n, AnimationPath::Weights},
                     {4, n, AnimationPath::Translation}};

    Transform trs;
    std::vector<float> w;
    CHECK(sampleChannel(anim, anim.channels[0], 0.5, {&trs, &w}));
    CHECK(trs.translation == glm::dvec3(1, 0.5, 0)); // a quarter of the way
    CHECK(trs.scale == glm::dvec3(1, 1, 1));         // the other parts are left alone
    CHECK(trs.rotation == glm::dquat(1, 0, 0, 0));
    CHECK(w.empty());

    CHECK(sampleChannel(anim, anim.channels[1], 0.999, {&trs, nullptr}));
    CHECK(trs.scale == glm::dvec3(1, 1, 1)); // STEP holds key 0 until key 1's time
    CHECK(sampleChannel(anim, anim.channels[1], 1.0, {&trs, nullptr}));
    CHECK(trs.scale == glm::dvec3(2, 3, 4));

    CHECK(sampleChannel(anim, anim.channels[2], 0.5, {&trs, nullptr}));
    CHECK(trs.rotation.w == doctest::Approx(std::cos(glm::pi<double>() / 8))); // 45 degrees
    CHECK(trs.rotation.z == doctest::Approx(std::sin(glm::pi<double>() / 8)));
    CHECK(trs.rotation.x == 0.0);
    CHECK(trs.rotation.y == 0.0);

    // Hermite at u = 1/2, dt = 2: h00 = h01 = 1/2, h10 = 1/8, h11 = -1/8, so
    // value = 1/2 (0,0) + 1/8 * 2 * (1,0) + 1/2 (1,2) - 1/8 * 2 * (0,0) = (0.75, 1).
    const Transform before = trs;
    CHECK(sampleChannel(anim, anim.channels[3], 1.0, {&trs, &w}));
    REQUIRE(w.size() == 2);
    CHECK(w[0] == doctest::Approx(0.75));
    CHECK(w[1] == doctest::Approx(1.0));
    CHECK(trs.translation == before.translation); // a weights channel leaves the TRS alone
    CHECK(trs.scale == before.scale);

    // u = 1/2, dt = 1: x = 1/8 * 3 + 1/2 * 1 = 0.875.
    CHECK(sampleChannel(anim, anim.channels[4], 0.5, {&trs, nullptr}));
    CHECK(trs.translation.x == doctest::Approx(0.875));
    CHECK(trs.translation.y == 0.0);

    // A channel whose part is not given is skipped and says so.
    std::vector<float> untouched = {7.0f};
    CHECK_FALSE(sampleChannel(anim, anim.channels[3], 1.0, {&trs, nullptr}));
    CHECK_FALSE(sampleChannel(anim, anim.channels[0], 1.0, {nullptr, &untouched}));
    CHECK(untouched == std::vector<float>{7.0f});
    CHECK(trs.translation.x == doctest::Approx(0.875));
}
