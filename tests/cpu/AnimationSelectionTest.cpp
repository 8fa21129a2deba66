// Choosing which animation clips play (scenegraph/AnimationSelection.h) on a committed file with
// three clips (tests/data/animation/make_clips.py): "Rise" and "Sink" move the node Left,
// "Turn" turns the node Right. Expected poses are worked out from the file's keys by hand.

#include "scenegraph/AnimationSelection.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/Scene.h"

#include <doctest/doctest.h>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

using namespace penumbra;

namespace {

const char* const kClips = PENUMBRA_TEST_DATA_DIR "/animation/clips.gltf";
constexpr NodeId kLeft{0u}, kRight{1u};

Scene loadClips() {
    LoadReport report;
    std::optional<Scene> scene = loadGltf(kClips, report);
    INFO(report.error);
    REQUIRE(scene);
    REQUIRE(scene->animations.size() == 3);
    return std::move(*scene);
}

// The scene posed at `time` with the clips `spec` names.
void pose(Scene& scene, const char* spec, double time) {
    std::string error;
    const std::optional<AnimationSelection> selection =
        parseAnimationSelection(spec, scene.animations, error);
    INFO(error);
    REQUIRE(selection);
    applyAnimationSelection(scene, *selection);
    scene.update(time);
}

glm::dvec3 position(const Scene& scene, NodeId node) {
    return glm::dvec3(scene.worldMatrix(node)[3]);
}

// Right's turn about z in degrees, from its world matrix's x axis.
double rightTurnDegrees(const Scene& scene) {
    const glm::dvec3 x(scene.worldMatrix(kRight)[0]);
    return glm::degrees(std::atan2(x.y, x.x));
}

} // namespace

TEST_CASE("animation selection: all, none, indices and names, in the order given") {
    const Scene scene = loadClips();
    std::string error;
    auto parse = [&](const char* text) {
        std::optional<AnimationSelection> s =
            parseAnimationSelection(text, scene.animations, error);
        INFO(text, ": ", error);
        REQUIRE(s);
        return *s;
    };
    CHECK(parse("all") == AnimationSelection{});
    CHECK(parse("none") == AnimationSelection{false, {}});
    CHECK(parse("1") == AnimationSelection{false, {AnimationId{1u}}});
    CHECK(parse("Turn") == AnimationSelection{false, {AnimationId{1u}}});
    CHECK(parse("2,Rise") == AnimationSelection{false, {AnimationId{2u}, AnimationId{0u}}});
    // A clip named twice plays once, where it was first named.
    CHECK(parse("Sink,0,2") == AnimationSelection{false, {AnimationId{2u}, AnimationId{0u}}});
}

TEST_CASE("animation selection: an unknown clip is refused with the clips there are") {
    const Scene scene = loadClips();
    std::string error;
    auto refused = [&](const char* text) {
        error.clear();
        CHECK_FALSE(parseAnimationSelection(text, scene.animations, error));
        return error;
    };
    const std::string clips = "the scene's animations: 0: Rise, 1 s; 1: Turn, 2 s; 2: Sink, 1 s; "
                              "or all, none";
    CHECK(refused("Jump") == "no animation named 'Jump' (" + clips + ")");
    CHECK(refused("3") == "no animation number '3' (" + clips + ")");
    CHECK(refused("99999999999999999999") ==
          "no animation number '99999999999999999999' (" + clips + ")");
    CHECK(refused("rise") == "no animation named 'rise' (" + clips + ")"); // names are exact
    CHECK(refused("0,,1") == "'0,,1': an empty entry in the list");
    CHECK(refused("") == "'': an empty entry in the list");
    CHECK(refused("0,all") == "'0,all': 'all' stands alone, not in a list");
    CHECK(refused("none,1") == "'none,1': 'none' stands alone, not in a list");
    const std::vector<Animation> noClips;
    CHECK_FALSE(parseAnimationSelection("0", noClips, error));
    CHECK(error == "no animation number '0' (the scene has no animations)");
    CHECK(parseAnimationSelection("all", noClips, error));
    CHECK(clipList(noClips) == "none");
    CHECK(clipLabel(scene.animations, 2) == "2: Sink, 1 s");
}

TEST_CASE("animation selection: only the chosen clips' channels move") {
    Scene scene = loadClips();
    const glm::dvec3 leftRest(-1.5, 0, 0), rightRest(1.5, 0, 0);

    pose(scene, "Turn", 1.0); // half of 0..2 s: 45 degrees; Left stays at rest
    CHECK(position(scene, kLeft) == leftRest);
    CHECK(rightTurnDegrees(scene) == doctest::Approx(45.0));
    CHECK(position(scene, kRight) == rightRest);

    pose(scene, "Rise", 0.25); // Right back at rest, Left a quarter of the way up
    CHECK(rightTurnDegrees(scene) == doctest::Approx(0.0));
    CHECK(position(scene, kLeft).y == doctest::Approx(0.25));
    CHECK(position(scene, kLeft).x == doctest::Approx(-1.5));

    // Both Rise and Sink write Left's translation: the later one in the list wins. At t = 1,
    // Rise is at y = 1 and Sink (0.5..1.5 s) half way down, y = -0.5.
    pose(scene, "Sink,Rise", 1.0);
    CHECK(position(scene, kLeft).y == doctest::Approx(1.0));
    pose(scene, "Rise,Sink", 1.0);
    CHECK(position(scene, kLeft).y == doctest::Approx(-0.5));
    CHECK(rightTurnDegrees(scene) == doctest::Approx(0.0));

    pose(scene, "all", 1.0); // file order: Sink after Rise; Turn turns Right
    CHECK(position(scene, kLeft).y == doctest::Approx(-0.5));
    CHECK(rightTurnDegrees(scene) == doctest::Approx(45.0));

    pose(scene, "none", 1.0); // the rest pose, whatever played before
    CHECK(position(scene, kLeft) == leftRest);
    CHECK(rightTurnDegrees(scene) == doctest::Approx(0.0));
}

TEST_CASE("animation selection: the result does not depend on what played before") {
    Scene fresh = loadClips();
    pose(fresh, "Rise", 0.5);
    Scene used = loadClips();
    pose(used, "all", 1.7);
    pose(used, "Turn,Sink", 0.9);
    pose(used, "Rise", 0.5);
    CHECK(used.worldMatrices() == fresh.worldMatrices());
    // The shutter's evaluation follows the same selection.
    std::vector<glm::dmat4> evaluated;
    used.evaluateWorldMatrices(0.5, evaluated);
    CHECK(evaluated == fresh.worldMatrices());
}

TEST_CASE("animation selection: the clock's loop is the longest playing clip") {
    Scene scene = loadClips();
    pose(scene, "all", 0.0);
    CHECK(playingAnimationsEnd(scene) == 2.0);
    pose(scene, "Sink", 0.0);
    CHECK(playingAnimationsEnd(scene) == 1.5); // its end time, not its 1 s duration
    pose(scene, "Rise", 0.0);
    CHECK(playingAnimationsEnd(scene) == 1.0);
    pose(scene, "none", 0.0);
    CHECK(playingAnimationsEnd(scene) == 0.0);
}
