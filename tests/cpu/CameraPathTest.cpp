// Camera paths: the splines pass through their keys, are C1 in time, keep unit quaternions,
// move at constant speed when asked, clamp and loop at the ends; JSON errors say where.

#include "scenegraph/CameraPath.h"
#include "scenegraph/CameraPathJson.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace penumbra;

namespace {

// Unevenly spaced keys in space and time, so centripetal parameterisation and the time scaling
// are both exercised.
std::vector<CameraKeyframe> wigglyKeys() {
    const std::vector<std::pair<double, glm::dvec3>> points{{0.0, {0, 1, 8}},   {0.7, {3, 1.5, 7}},
                                                            {2.0, {8, 2, 0}},   {2.5, {7, 2.5, -4}},
                                                            {4.0, {-2, 1, -8}}, {5.5, {-6, 3, 1}}};
    std::vector<CameraKeyframe> keys;
    for (const auto& [time, position] : points) {
        CameraKeyframe key;
        key.time = time;
        key.position = position;
        key.target = glm::dvec3(0.0, 0.5, 0.0);
        key.yfov = 0.6 + 0.05 * time;
        keys.push_back(key);
    }
    return keys;
}

CameraPath makePath(std::vector<CameraKeyframe> keys, CameraPathOptions options = {}) {
    std::string error;
    std::optional<CameraPath> path = CameraPath::create(std::move(keys), options, error);
    REQUIRE_MESSAGE(path.has_value(), error);
    return *path;
}

// Orbit keys around (0, 1, 0), the last repeating the first.
std::vector<CameraKeyframe> orbitKeys(int count, double radius) {
    std::vector<CameraKeyframe> keys;
    for (int i = 0; i <= count; ++i) {
        const double angle = 2.0 * 3.14159265358979 * (i % count) / count;
        CameraKeyframe key;
        key.time = i;
        key.position = {radius * std::sin(angle), 3.0, radius * std::cos(angle)};
        key.target = glm::dvec3(0.0, 1.0, 0.0);
        keys.push_back(key);
    }
    return keys;
}

double rotationDistance(glm::dquat a, glm::dquat b) {
    return 1.0 - std::abs(glm::dot(a, b));
}

std::string parseError(const std::string& text) {
    std::string error;
    CHECK_FALSE(parseCameraPath(text, "bad.json", error).has_value());
    return error;
}

} // namespace

TEST_CASE("camera path passes through every keyframe") {
    for (OrientationBlend blend :
         {OrientationBlend::Slerp, OrientationBlend::Squad, OrientationBlend::LookAt}) {
        CAPTURE(int(blend));
        CameraPathOptions options;
        options.orientation = blend;
        const CameraPath path = makePath(wigglyKeys(), options);
        for (const CameraKeyframe& key : path.keyframes()) {
            const CameraPose pose = path.sample(key.time);
            CHECK(glm::length(pose.position - key.position) < 1e-9);
            CHECK(rotationDistance(pose.orientation, key.orientation) < 1e-9);
            CHECK(pose.yfov == doctest::Approx(key.yfov));
        }
    }
}

TEST_CASE("camera path positions are C1 at the keys") {
    const CameraPath path = makePath(wigglyKeys());
    const double h = 1e-6;
    const auto& keys = path.keyframes();
    for (size_t i = 1; i + 1 < keys.size(); ++i) {
        CAPTURE(i);
        const double t = keys[i].time;
        const glm::dvec3 p = path.sample(t).position;
        const glm::dvec3 left = (p - path.sample(t - h).position) / h;
        const glm::dvec3 right = (path.sample(t + h).position - p) / h;
        // One-sided differences carry O(h) error; a corner would differ by O(1).
        CHECK(glm::length(left - right) < 1e-4 * std::max(1.0, glm::length(left)));
        CHECK(glm::length(left) > 0.1); // the camera moves through the key, it does not stop
    }
}

TEST_CASE("camera path orientations are unit quaternions") {
    for (OrientationBlend blend :
         {OrientationBlend::Slerp, OrientationBlend::Squad, OrientationBlend::LookAt}) {
        CameraPathOptions options;
        options.orientation = blend;
        const CameraPath path = makePath(wigglyKeys(), options);
        for (double t = -1.0; t <= 6.5; t += 0.013)
            REQUIRE(glm::length(path.sample(t).orientation) == doctest::Approx(1.0).epsilon(1e-12));
    }
}

TEST_CASE("camera path slerp takes the short way round") {
    std::vector<CameraKeyframe> keys(2);
    keys[1].time = 1.0;
    keys[0].orientation = glm::angleAxis(0.1, glm::dvec3(0, 1, 0));
    // The same rotation as angle 0.3, written on the far hemisphere.
    keys[1].orientation = -glm::angleAxis(0.3, glm::dvec3(0, 1, 0));
    const CameraPath path = makePath(keys);
    const glm::dquat middle = path.sample(0.5).orientation;
    CHECK(rotationDistance(middle, glm::angleAxis(0.2, glm::dvec3(0, 1, 0))) < 1e-12);
}

TEST_CASE("camera path with constant speed moves within 1 percent of its mean speed") {
    CameraPathOptions options;
    options.constantSpeed = true;
    const CameraPath path = makePath(wigglyKeys(), options);
    const double meanSpeed = path.length() / path.duration();
    double worst = 0.0;
    const double dt = 1e-4;
    for (double t = 0.01; t < path.duration() - 0.01; t += 0.01) {
        const double speed =
            glm::length(path.sample(t + dt).position - path.sample(t - dt).position) / (2 * dt);
        worst = std::max(worst, std::abs(speed / meanSpeed - 1.0));
    }
    MESSAGE("worst relative speed error: " << worst);
    CHECK(worst < 0.01);
    // Without reparameterisation the same keys give very uneven speeds (the test can fail).
    const CameraPath timed = makePath(wigglyKeys());
    const double slow = glm::length(timed.sample(0.31).position - timed.sample(0.29).position);
    const double fast = glm::length(timed.sample(2.26).position - timed.sample(2.24).position);
    CHECK(std::abs(fast / slow - 1.0) > 0.2);
    // And the ends stay where they are.
    CHECK(glm::length(path.sample(0.0).position - path.keyframes().front().position) < 1e-9);
    CHECK(glm::length(path.sample(5.5).position - path.keyframes().back().position) < 1e-9);
}

TEST_CASE("camera path ease starts and ends at rest and reaches the end on time") {
    CameraPathOptions options;
    options.easeIn = 1.0;
    options.easeOut = 0.5;
    const CameraPath path = makePath(wigglyKeys(), options);
    CHECK(path.keyParameter(0.0) == doctest::Approx(0.0));
    CHECK(path.keyParameter(5.5) == doctest::Approx(5.5));
    CHECK(path.keyParameter(1e-4) < 1e-6);             // quadratic start: speed 0
    CHECK(5.5 - path.keyParameter(5.5 - 1e-4) < 1e-6); // quadratic stop
    double previous = -1.0;
    for (double t = 0.0; t <= 5.5; t += 0.01) { // monotone
        const double u = path.keyParameter(t);
        CHECK(u >= previous);
        previous = u;
    }
}

TEST_CASE("camera path clamps before the first and after the last keyframe") {
    const CameraPath path = makePath(wigglyKeys());
    const auto& keys = path.keyframes();
    CHECK(glm::length(path.sample(-3.0).position - keys.front().position) < 1e-12);
    CHECK(glm::length(path.sample(99.0).position - keys.back().position) < 1e-12);
    CHECK(rotationDistance(path.sample(99.0).orientation, keys.back().orientation) < 1e-12);
}

TEST_CASE("camera path loops with its period and is C1 across the seam") {
    CameraPathOptions options;
    options.ends = PathEnds::Loop;
    options.orientation = OrientationBlend::Squad;
    const CameraPath path = makePath(orbitKeys(8, 9.0), options);
    const double period = path.duration();
    for (double t : {0.25, 1.5, 3.75}) {
        CHECK(glm::length(path.sample(t + period).position - path.sample(t).position) < 1e-9);
        CHECK(glm::length(path.sample(t - 2 * period).position - path.sample(t).position) < 1e-9);
    }
    const double h = 1e-6;
    const glm::dvec3 p = path.sample(0.0).position;
    const glm::dvec3 left = (p - path.sample(-h).position) / h;
    const glm::dvec3 right = (path.sample(h).position - p) / h;
    CHECK(glm::length(left - right) < 1e-4 * glm::length(left));
    // Eight keys of a 9 m circle: the spline stays within 2% of the radius (Catmull-Rom cuts
    // the arcs slightly inside).
    for (double t = 0.0; t < period; t += 0.05) {
        const glm::dvec3 q = path.sample(t).position;
        CHECK(std::hypot(q.x, q.z) == doctest::Approx(9.0).epsilon(0.02));
    }
}

TEST_CASE("camera path look-at keeps the target in the centre of the view") {
    CameraPathOptions options;
    options.orientation = OrientationBlend::LookAt;
    const CameraPath path = makePath(orbitKeys(4, 9.0), options);
    for (double t = 0.0; t <= 4.0; t += 0.1) {
        const CameraPose pose = path.sample(t);
        const glm::dvec3 forward = pose.orientation * glm::dvec3(0.0, 0.0, -1.0);
        const glm::dvec3 toTarget = glm::normalize(glm::dvec3(0.0, 1.0, 0.0) - pose.position);
        CHECK(glm::dot(forward, toTarget) > 1.0 - 1e-9);
    }
}

TEST_CASE("camera path rejects keys that cannot make a path") {
    std::string error;
    std::vector<CameraKeyframe> keys = wigglyKeys();
    keys[3].time = keys[2].time;
    CHECK_FALSE(CameraPath::create(keys, {}, error));
    CHECK(error.find("keyframe 3: time") != std::string::npos);

    keys = wigglyKeys();
    keys[2].target = keys[2].position;
    CHECK_FALSE(CameraPath::create(keys, {}, error));
    CHECK(error.find("keyframe 2: target") != std::string::npos);

    CameraPathOptions loop;
    loop.ends = PathEnds::Loop;
    CHECK_FALSE(CameraPath::create(wigglyKeys(), loop, error));
    CHECK(error.find("keyframe 5: a looping path must end where it starts") != std::string::npos);

    CameraPathOptions ease;
    ease.easeIn = 4.0;
    ease.easeOut = 2.0;
    CHECK_FALSE(CameraPath::create(wigglyKeys(), ease, error));
    CHECK(error.find("easeIn") != std::string::npos);

    CHECK_FALSE(CameraPath::create({CameraKeyframe{}}, {}, error));
    CHECK(error.find("at least 2 keyframes") != std::string::npos);
}

TEST_CASE("camera path JSON errors name the file, keyframe and field") {
    const std::string head =
        R"({"keyframes": [{"time": 0, "position": [0,0,5], "target": [0,0,0]},)";
    CHECK(
        parseError(head + R"({"time": 1, "position": [1, "x", 5], "target": [0,0,0]}]})") ==
        "bad.json: keyframe 1: field 'position': expected an array of 3 numbers, got [1,\"x\",5]");
    CHECK(parseError(head + R"({"time": 1, "position": [1,0,5]}]})") ==
          "bad.json: keyframe 1: give exactly one of 'target' (look at) and 'rotation' "
          "(quaternion x y z w)");
    CHECK(parseError(head + R"({"time": 1, "postion": [1,0,5], "target": [0,0,0]}]})") ==
          "bad.json: keyframe 1: unknown field 'postion' (a typo?)");
    CHECK(parseError(head + R"({"time": "soon", "position": [1,0,5], "target": [0,0,0]}]})") ==
          "bad.json: keyframe 1: field 'time': expected a number, got \"soon\"");
    CHECK(parseError(head + R"({"position": [1,0,5], "target": [0,0,0]}]})") ==
          "bad.json: keyframe 1: field 'time' is missing");
    CHECK(parseError(head + R"({"time": 1, "position": [1,0,5], "rotation": [0,0,0,0]}]})") ==
          "bad.json: keyframe 1: rotation is not a non-zero quaternion");
    CHECK(parseError(R"({"ends": "bounce", "keyframes": []})") ==
          "bad.json: field 'ends': expected one of \"clamp\", \"loop\", got \"bounce\"");
    CHECK(parseError("{\"keyframes\": [").rfind("bad.json: not valid JSON: ", 0) == 0);
    std::string error;
    CHECK_FALSE(loadCameraPath("/nonexistent/path.json", error));
    CHECK(error == "/nonexistent/path.json: cannot open the camera path");
}

TEST_CASE("camera path JSON round-trips through save and load") {
    CameraPathOptions options;
    options.orientation = OrientationBlend::Squad;
    options.constantSpeed = true;
    options.easeIn = 0.5;
    std::vector<CameraKeyframe> keys = wigglyKeys();
    keys[1].target.reset();
    keys[1].orientation = glm::angleAxis(0.4, glm::normalize(glm::dvec3(0.2, 1, 0)));
    const CameraPath path = makePath(keys, options);
    const auto file = std::filesystem::temp_directory_path() / "penumbra-path-roundtrip.json";
    REQUIRE(saveCameraPath(file, path).empty());
    std::string error;
    std::optional<CameraPath> loaded = loadCameraPath(file, error);
    REQUIRE_MESSAGE(loaded, error);
    for (double t = 0.0; t < 5.5; t += 0.37) {
        CHECK(glm::length(loaded->sample(t).position - path.sample(t).position) < 1e-9);
        CHECK(rotationDistance(loaded->sample(t).orientation, path.sample(t).orientation) < 1e-9);
    }
}

TEST_CASE("the bundled demo orbit path loads and starts at the demo camera") {
    std::string error;
    std::optional<CameraPath> path =
        loadCameraPath(std::filesystem::path(PENUMBRA_DEFAULT_SCENE).parent_path().parent_path() /
                           "paths" / "demo_orbit.json",
                       error);
    REQUIRE_MESSAGE(path, error);
    CHECK(glm::length(path->sample(0.0).position - glm::dvec3(-1.0, 3.8, 9.5)) < 1e-6);
    CHECK(path->options().ends == PathEnds::Loop);
}

TEST_CASE("a keyframe recorded from a camera matrix reproduces that view") {
    CameraPathOptions options;
    options.orientation = OrientationBlend::Squad;
    const CameraPath path = makePath(wigglyKeys(), options);
    std::vector<CameraKeyframe> recorded;
    for (double t : {0.0, 1.1, 2.3, 4.0})
        recorded.push_back(keyframeFromWorldMatrix(t, path.sample(t).worldMatrix(), 0.7));
    const CameraPath replay = makePath(recorded);
    for (const CameraKeyframe& key : recorded) {
        const CameraPose original = path.sample(key.time);
        CHECK(glm::length(replay.sample(key.time).position - original.position) < 1e-9);
        CHECK(rotationDistance(replay.sample(key.time).orientation, original.orientation) < 1e-9);
    }
}
