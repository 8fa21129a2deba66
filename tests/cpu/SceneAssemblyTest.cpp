// Appending and instancing scenes (the benchmark's stress grid): ids shifted, meshes shared by
// instances, animations retargeted so every instance moves on its own nodes.

#include "scenegraph/SceneAssembly.h"

#include <glm/gtc/matrix_transform.hpp>

#include <doctest/doctest.h>

using namespace penumbra;

namespace {

// A parent with one triangle and a textured material, a child sliding along +x from 0 to 2 over
// one second, and a light on the child.
Scene slidingPair() {
    Scene scene;
    scene.images.push_back({});
    Texture texture;
    texture.image = ImageId{0u};
    scene.textures.push_back(texture);
    Material material;
    material.baseColorTexture.texture = TextureId{0u};
    scene.materials.push_back(material);
    Primitive triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.material = MaterialId{0u};
    Mesh mesh;
    mesh.primitives.push_back(triangle);
    scene.meshes.push_back(mesh);
    scene.lights.push_back({});

    Node parent;
    parent.mesh = MeshId{0u};
    const NodeId p = scene.addNode(parent);
    Node child;
    child.mesh = MeshId{0u};
    child.light = LightId{0u};
    const NodeId c = scene.addNode(child);
    scene.setParent(c, p);

    AnimationSampler slide;
    slide.times = {0.0f, 1.0f};
    slide.values = {0, 0, 0, 2, 0, 0};
    Animation animation;
    animation.samplers.push_back(slide);
    animation.channels.push_back({0, c, AnimationPath::Translation});
    scene.animations.push_back(animation);
    REQUIRE(scene.finalize() == "");
    return scene;
}

glm::dvec3 origin(const Scene& scene, NodeId id) {
    return glm::dvec3(scene.worldMatrix(id)[3]);
}

} // namespace

TEST_CASE("appendScene shifts every id past what the target already holds") {
    Scene target = slidingPair();
    const Scene source = slidingPair();
    const SceneAsset asset =
        appendScene(target, source, glm::translate(glm::dmat4(1.0), {10, 0, 0}), "second");
    REQUIRE(target.finalize() == "");

    CHECK(target.meshes.size() == 2);
    CHECK(target.materials.size() == 2);
    CHECK(target.textures.size() == 2);
    CHECK(target.images.size() == 2);
    CHECK(target.lights.size() == 1); // cameras and lights stay behind unless asked for
    CHECK(target.materials[1].baseColorTexture.texture == TextureId{1u});
    CHECK(target.textures[1].image == ImageId{1u});
    CHECK(target.meshes[1].primitives[0].material == MaterialId{1u});
    REQUIRE(asset.nodeCount == 2);
    const NodeId parent{asset.firstNode};
    const NodeId child{asset.firstNode + 1};
    CHECK(target.node(parent).mesh == MeshId{1u});
    CHECK(!target.node(child).light.valid());
    CHECK(target.node(parent).parent == asset.root);
    CHECK(target.node(child).parent == parent);
    CHECK(target.triangleCount() == 4);
    CHECK(target.animations.size() == 2);
    CHECK(target.animations[1].channels[0].node == child);
}

TEST_CASE("instances share meshes and move on their own animation copies") {
    Scene target;
    const SceneAsset first = appendScene(target, slidingPair(), glm::dmat4(1.0), "first", true);
    const SceneAsset second =
        instantiate(target, first, glm::translate(glm::dmat4(1.0), {0, 0, -5}), "second");
    REQUIRE(target.finalize() == "");

    CHECK(target.meshes.size() == 1); // shared, not copied
    CHECK(target.triangleCount() == 4);
    CHECK(target.lightNodes().size() == 2);
    REQUIRE(second.animationCount == 1);
    REQUIRE(target.animations.size() == 2);

    target.update(0.5);
    const NodeId firstChild{first.firstNode + 1};
    const NodeId secondChild{second.firstNode + 1};
    CHECK(origin(target, firstChild).x == doctest::Approx(1.0));
    CHECK(origin(target, secondChild).x == doctest::Approx(1.0));
    CHECK(origin(target, secondChild).z == doctest::Approx(-5.0));
}

TEST_CASE("instantiating a deep chain copies it whole without recursion") {
    Scene source;
    NodeId previous = source.addNode({});
    for (int i = 1; i < 20000; ++i) {
        const NodeId next = source.addNode({});
        source.setParent(next, previous);
        previous = next;
    }
    REQUIRE(source.finalize() == "");
    Scene target;
    const SceneAsset asset = appendScene(target, source, glm::dmat4(1.0), "chain");
    const SceneAsset copy = instantiate(target, asset, glm::dmat4(1.0), "copy");
    REQUIRE(target.finalize() == "");
    CHECK(copy.nodeCount == 20000);
    CHECK(target.nodeCount() == 2 * 20000 + 2);
}

TEST_CASE("appended and instanced skins keep their joints, each copy its own nodes") {
    // A root node holding a skinned mesh whose two joints are its children.
    Scene source;
    Primitive triangle;
    triangle.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    triangle.influences.assign(3, {});
    triangle.influenceSets = 1;
    Mesh mesh;
    mesh.primitives.push_back(triangle);
    source.meshes.push_back(mesh);
    Node skinned;
    skinned.mesh = MeshId{0u};
    skinned.skin = SkinId{0u};
    const NodeId root = source.addNode(skinned);
    const NodeId jointA = source.addNode({}), jointB = source.addNode({});
    source.setParent(jointA, root);
    source.setParent(jointB, root);
    source.skins.push_back({"Skin", {jointA, jointB}, {glm::dmat4(1.0), glm::dmat4(1.0)}, root});
    source.sceneRoots.push_back({"Scene", {root}});
    REQUIRE(source.finalize() == "");

    Scene target = slidingPair(); // 2 nodes, no skins
    target.skins.push_back({"Earlier", {NodeId{0u}}, {glm::dmat4(1.0)}, NodeId::invalid()});
    const SceneAsset asset = appendScene(target, source, glm::dmat4(1.0), "first");
    const SceneAsset copy = instantiate(target, asset, glm::dmat4(1.0), "second");
    REQUIRE(target.finalize() == "");
    CHECK(asset.firstSkin == 1);
    CHECK(asset.skinCount == 1);
    CHECK(copy.firstSkin == 2);
    REQUIRE(target.skins.size() == 3);
    // Nodes: 2 of slidingPair, the placement "first" (2), its copies 3..5, "second" (6), 7..9.
    CHECK(target.node(NodeId{3u}).skin == SkinId{1u});
    CHECK(target.node(NodeId{7u}).skin == SkinId{2u});
    CHECK(target.skins[1].joints == std::vector<NodeId>{NodeId{4u}, NodeId{5u}});
    CHECK(target.skins[1].skeleton == NodeId{3u});
    CHECK(target.skins[2].joints == std::vector<NodeId>{NodeId{8u}, NodeId{9u}});
    CHECK(target.skins[2].skeleton == NodeId{7u});
    CHECK(target.skins[0].joints == std::vector<NodeId>{NodeId{0u}}); // untouched
}
