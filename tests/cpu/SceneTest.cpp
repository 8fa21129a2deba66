// Scene structure checks: cycles, roots, counts, cameras.

#include "scenegraph/Scene.h"
#include "scenegraph/Camera.h"

#include <doctest/doctest.h>

using namespace penumbra;

TEST_CASE("finalize refuses cycles and bad references with the node named") {
    Scene scene;
    const NodeId a = scene.addNode({});
    const NodeId b = scene.addNode({});
    scene.setParent(a, b);
    scene.setParent(b, a);
    CHECK(scene.finalize() == "node 0 is part of a parent/child cycle");

    Scene other;
    Node n;
    n.mesh = MeshId{3u};
    other.addNode(n);
    CHECK(other.finalize() == "node 0: mesh 3 does not exist (0 meshes)");
}

TEST_CASE("without glTF scenes every root node is shown and scenes can be switched") {
    Scene scene;
    scene.addNode({});
    scene.addNode({});
    REQUIRE(scene.finalize() == "");
    CHECK(scene.sceneRoots.size() == 1);
    CHECK(scene.activeNodes().size() == 2);

    Scene two;
    two.addNode({});
    two.addNode({});
    two.sceneRoots = {{"first", {NodeId{0u}}}, {"second", {NodeId{1u}}}};
    REQUIRE(two.finalize() == "");
    CHECK(two.activeNodes() == std::vector<NodeId>{NodeId{0u}});
    CHECK(two.setActiveScene(1) == "");
    CHECK(two.activeNodes() == std::vector<NodeId>{NodeId{1u}});
    CHECK(two.setActiveScene(2) == "scene 2 does not exist (2 scenes)");
}

TEST_CASE("perspective projections: finite and infinite far plane (glTF 3.10.3)") {
    Camera cam;
    cam.yfov = 1.0;
    cam.znear = 0.5;
    cam.zfar = 100.0;
    const glm::dmat4 p = cam.projection(2.0);
    // A point on the near plane maps to depth -1, on the far plane to +1.
    const glm::dvec4 nearPoint = p * glm::dvec4(0, 0, -0.5, 1);
    const glm::dvec4 farPoint = p * glm::dvec4(0, 0, -100, 1);
    CHECK(nearPoint.z / nearPoint.w == doctest::Approx(-1.0));
    CHECK(farPoint.z / farPoint.w == doctest::Approx(1.0));
    CHECK(p[1][1] == doctest::Approx(1.0 / std::tan(0.5)));
    CHECK(p[0][0] == doctest::Approx(1.0 / std::tan(0.5) / 2.0));

    Camera infinite = cam;
    infinite.zfar = std::numeric_limits<double>::infinity();
    REQUIRE(infinite.infiniteFar());
    const glm::dmat4 q = infinite.projection(2.0);
    const glm::dvec4 veryFar = q * glm::dvec4(0, 0, -1e12, 1);
    CHECK(veryFar.z / veryFar.w == doctest::Approx(1.0));
    const glm::dvec4 nearQ = q * glm::dvec4(0, 0, -0.5, 1);
    CHECK(nearQ.z / nearQ.w == doctest::Approx(-1.0));
}
