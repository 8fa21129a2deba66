// Local TRS matrices, the hierarchy's world matrices, and the previous-frame history.

#include "scenegraph/Transform.h"
#include "scenegraph/Bounds.h"
#include "scenegraph/Scene.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

using namespace penumbra;

namespace {
bool near(const glm::dmat4& a, const glm::dmat4& b, double eps = 1e-12) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (std::abs(a[c][r] - b[c][r]) > eps)
                return false;
    return true;
}
Transform moved(glm::dvec3 t) {
    Transform x;
    x.translation = t;
    return x;
}
} // namespace

TEST_CASE("TRS composes as translate * rotate * scale") {
    Transform t;
    t.translation = {1, 2, 3};
    t.rotation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(1, 2, 0.5)));
    t.scale = {2, -0.5, 3};
    const glm::dmat4 expected = glm::translate(glm::dmat4(1), t.translation) *
                                glm::mat4_cast(t.rotation) * glm::scale(glm::dmat4(1), t.scale);
    CHECK(near(t.toMatrix(), expected));
    // A point by hand: rotation of 90 degrees about z maps x to y.
    Transform q;
    q.rotation = glm::angleAxis(glm::half_pi<double>(), glm::dvec3(0, 0, 1));
    const glm::dvec4 p = q.toMatrix() * glm::dvec4(1, 0, 0, 1);
    CHECK(p.x == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(p.y == doctest::Approx(1.0));
}

TEST_CASE("world matrices follow the hierarchy of matrix and TRS nodes") {
    Scene scene;
    Node root;
    root.trs = moved({10, 0, 0});
    Node child;
    child.matrix = glm::scale(glm::dmat4(1), glm::dvec3(2.0));
    Node grandchild;
    grandchild.trs = moved({0, 1, 0});
    const NodeId a = scene.addNode(root);
    const NodeId b = scene.addNode(child);
    const NodeId c = scene.addNode(grandchild);
    scene.setParent(b, a);
    scene.setParent(c, b);
    REQUIRE(scene.finalize() == "");
    // grandchild origin: translate 10 * scale 2 * (0,1,0) = (10, 2, 0)
    const glm::dvec3 origin = glm::dvec3(scene.worldMatrix(c)[3]);
    CHECK(origin == glm::dvec3(10, 2, 0));
    CHECK(scene.activeNodes().size() == 3);
    CHECK(scene.activeNodes()[0] == a); // parents first
}

TEST_CASE("only changed subtrees are recomputed, and siblings keep their matrices") {
    Scene scene;
    const NodeId root = scene.addNode({});
    const NodeId left = scene.addNode({});
    const NodeId right = scene.addNode({});
    scene.setParent(left, root);
    scene.setParent(right, root);
    REQUIRE(scene.finalize() == "");
    scene.setTransform(left, moved({1, 0, 0}));
    scene.updateWorldTransforms();
    CHECK(glm::dvec3(scene.worldMatrix(left)[3]) == glm::dvec3(1, 0, 0));
    CHECK(glm::dvec3(scene.worldMatrix(right)[3]) == glm::dvec3(0, 0, 0));
    scene.setTransform(root, moved({0, 5, 0}));
    scene.updateWorldTransforms();
    CHECK(glm::dvec3(scene.worldMatrix(left)[3]) == glm::dvec3(1, 5, 0));
    CHECK(glm::dvec3(scene.worldMatrix(right)[3]) == glm::dvec3(0, 5, 0));
}

TEST_CASE("previous-frame world matrices: first update, motion, history reset") {
    Scene scene;
    const NodeId n = scene.addNode({});
    REQUIRE(scene.finalize() == "");
    scene.setTransform(n, moved({1, 0, 0}));
    scene.update(0.0);
    // First update: no history yet, so previous equals current (zero velocity).
    CHECK(scene.previousWorldMatrix(n) == scene.worldMatrix(n));
    scene.setTransform(n, moved({2, 0, 0}));
    scene.update(1.0);
    CHECK(glm::dvec3(scene.previousWorldMatrix(n)[3]) == glm::dvec3(1, 0, 0));
    CHECK(glm::dvec3(scene.worldMatrix(n)[3]) == glm::dvec3(2, 0, 0));
    // Not moving: previous catches up.
    scene.update(2.0);
    CHECK(scene.previousWorldMatrix(n) == scene.worldMatrix(n));
    // Teleport with a history reset: no velocity on the next frame.
    scene.setTransform(n, moved({100, 0, 0}));
    scene.resetHistory();
    scene.update(3.0);
    CHECK(glm::dvec3(scene.previousWorldMatrix(n)[3]) == glm::dvec3(100, 0, 0));
}

TEST_CASE("Aabb::transformed equals the box around the eight transformed corners") {
    Aabb box;
    box.extend(glm::dvec3(-1, -2, -3));
    box.extend(glm::dvec3(4, 5, 6));
    const glm::dmat4 m = glm::translate(glm::dmat4(1), glm::dvec3(7, -1, 2)) *
                         glm::rotate(glm::dmat4(1), 0.9, glm::normalize(glm::dvec3(1, 1, 0))) *
                         glm::scale(glm::dmat4(1), glm::dvec3(1, -2, 0.5));
    Aabb expected;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 corner(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                                i & 4 ? box.max.z : box.min.z);
        expected.extend(glm::dvec3(m * glm::dvec4(corner, 1.0)));
    }
    const Aabb got = box.transformed(m);
    for (int a = 0; a < 3; ++a) {
        CHECK(got.min[a] == doctest::Approx(expected.min[a]));
        CHECK(got.max[a] == doctest::Approx(expected.max[a]));
    }
    CHECK(Aabb{}.transformed(m).empty());
}

TEST_CASE("a 100 000-deep chain updates without recursion") {
    Scene scene;
    NodeId previous = scene.addNode({});
    const NodeId first = previous;
    for (int i = 1; i < 100000; ++i) {
        const NodeId n = scene.addNode([] {
            Node node;
            node.trs = moved({0, 0.001, 0});
            return node;
        }());
        scene.setParent(n, previous);
        previous = n;
    }
    REQUIRE(scene.finalize() == "");
    CHECK(scene.activeNodes().front() == first);
    CHECK(scene.worldMatrix(previous)[3].y == doctest::Approx(99.999).epsilon(1e-9));
}
