// Scene structure checks: cycles, roots, counts, cameras.

#include "scenegraph/Scene.h"
#include "scenegraph/Camera.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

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

namespace {
double largestDifference(const glm::dmat4& a, const glm::dmat4& b) {
    double d = 0.0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}
} // namespace

TEST_CASE("evaluateWorldMatrices equals update at that time and changes nothing") {
    LoadReport report;
    std::optional<Scene> loaded = loadGltf(PENUMBRA_DEFAULT_SCENE, report);
    REQUIRE(loaded);
    Scene& scene = *loaded;
    REQUIRE(scene.animations.size() == 2);
    scene.update(0.4);
    const std::vector<NodeId> order = scene.activeNodes();
    std::vector<glm::dmat4> before, previousBefore;
    for (NodeId id : order) {
        before.push_back(scene.worldMatrix(id));
        previousBefore.push_back(scene.previousWorldMatrix(id));
    }
    size_t moved = 0;
    for (double t : {0.1, 1.3, 2.75}) {
        std::vector<glm::dmat4> evaluated;
        std::as_const(scene).evaluateWorldMatrices(t, evaluated);
        REQUIRE(evaluated.size() == scene.nodeCount());
        for (size_t k = 0; k < order.size(); ++k) { // the scene itself is untouched
            CHECK(largestDifference(scene.worldMatrix(order[k]), before[k]) == 0.0);
            CHECK(largestDifference(scene.previousWorldMatrix(order[k]), previousBefore[k]) == 0.0);
        }
        Scene updated = scene;
        updated.update(t);
        for (NodeId id : order) {
            CHECK(largestDifference(evaluated[id.index()], updated.worldMatrix(id)) < 1e-12);
            if (largestDifference(evaluated[id.index()], scene.worldMatrix(id)) > 1e-6)
                ++moved;
        }
    }
    CHECK(moved > 0); // the demo's animations really move nodes between these times
}

TEST_CASE("evaluateWorldMatrices composes an animated parent with its child") {
    Scene scene;
    Node parentNode, childNode;
    childNode.trs.translation = glm::dvec3(2.0, 0.0, 0.0);
    const NodeId parent = scene.addNode(parentNode);
    const NodeId child = scene.addNode(childNode);
    scene.setParent(child, parent);
    // The parent slides along +Y from 0 to 4 over 2 s.
    Animation slide;
    AnimationSampler sampler;
    sampler.times = {0.0f, 2.0f};
    sampler.values = {0.0f, 0.0f, 0.0f, 0.0f, 4.0f, 0.0f};
    slide.samplers.push_back(sampler);
    slide.channels.push_back({0, parent, AnimationPath::Translation});
    scene.animations.push_back(slide);
    REQUIRE(scene.finalize() == "");
    std::vector<glm::dmat4> world;
    scene.evaluateWorldMatrices(0.5, world);
    CHECK(glm::dvec3(world[child.index()][3]).x == doctest::Approx(2.0));
    CHECK(glm::dvec3(world[child.index()][3]).y == doctest::Approx(1.0));
    CHECK(glm::dvec3(world[parent.index()][3]).y == doctest::Approx(1.0));
    CHECK(glm::dvec3(scene.worldMatrix(child)[3]).y == 0.0); // not updated: no mutation
}

TEST_CASE("a scene's identity is new at every construction and assignment, never reused") {
    Scene a;
    Scene b;
    CHECK(a.identity() != 0);
    CHECK(a.identity() != b.identity());

    // Edits in place keep it: it names the object, not its contents.
    const uint64_t first = a.identity();
    a.addNode({});
    REQUIRE(a.finalize().empty());
    a.update(0.0);
    CHECK(a.identity() == first);

    const Scene copy = a; // same contents, another scene
    CHECK(copy.identity() != first);
    CHECK(copy.nodeCount() == 1);
    CHECK(a.identity() == first);

    // A move changes both: the target holds a's contents, a holds none.
    const Scene moved = std::move(a);
    CHECK(moved.identity() != first);
    CHECK(moved.nodeCount() == 1);
    const uint64_t afterMove = a.identity(); // NOLINT(bugprone-use-after-move): moved-from state
    CHECK(afterMove != first);
    CHECK(afterMove != moved.identity());

    const uint64_t beforeAssign = b.identity();
    b = copy;
    CHECK(b.identity() != beforeAssign);
    CHECK(b.identity() != copy.identity());
    const uint64_t copyBefore = b.identity();
    Scene source;
    const uint64_t sourceBefore = source.identity();
    b = std::move(source);
    CHECK(b.identity() != copyBefore);
    CHECK(source.identity() != sourceBefore); // NOLINT(bugprone-use-after-move)

    // A scene built in the storage of a destroyed one is a new scene (the renderer's cache key).
    std::optional<Scene> storage;
    storage.emplace();
    const uint64_t old = storage->identity();
    const Scene* address = &*storage;
    storage.reset();
    storage.emplace();
    CHECK(&*storage == address);
    CHECK(storage->identity() != old);
    // Every value seen is above all earlier ones: a counter, never reused.
    CHECK(storage->identity() > old);
    CHECK(storage->identity() > b.identity());
}
