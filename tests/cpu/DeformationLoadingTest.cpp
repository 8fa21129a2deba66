// Skins, morph weights and EXT_mesh_gpu_instancing on the CPU: hand-made files (built here,
// buffers as data URIs) load with the values written in them, bad ones give their exact error,
// and the scene keeps previous-frame morph weights with the same history rule as matrices.

#include "scenegraph/DataUri.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/PosedBounds.h"
#include "scenegraph/SceneSummary.h"
#include "scenegraph/VertexBounds.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <string>
#include <vector>

using namespace penumbra;

namespace {

// A buffer assembled view by view; each view 4-byte aligned.
struct BufferBuilder {
    std::vector<uint8_t> bytes;
    std::string views;
    int count = 0;
    template <typename T>
    int add(const std::vector<T>& values) {
        while (bytes.size() % 4)
            bytes.push_back(0);
        const size_t offset = bytes.size();
        bytes.resize(offset + values.size() * sizeof(T));
        std::memcpy(bytes.data() + offset, values.data(), values.size() * sizeof(T));
        views += std::string(count ? "," : "") +
                 "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) +
                 ",\"byteLength\":" + std::to_string(values.size() * sizeof(T)) + "}";
        return count++;
    }
};

struct SkinFile {
    int jointType = 5121;       // JOINTS_0 component type
    int weightType = 5121;      // WEIGHTS_0 component type (normalized unless float)
    uint8_t farJoint = 1;       // the joint vertex 1 uses
    int weightCount = 3;        // elements of WEIGHTS_0
    bool secondSet = true;      // JOINTS_1/WEIGHTS_1
    bool weightsPresent = true; // WEIGHTS_0 at all
    std::string instancing;     // EXT_mesh_gpu_instancing attributes of node 0 (JSON)
    std::string extraAccessors; // appended to the accessor list (JSON)
    std::string targets;        // the primitive's "targets" (JSON), empty for none
    bool sparseViews = false;   // views 6 and 7 for a sparse target
};

// A triangle skinned to two joints (nodes 1 and 2, children of node 0's sibling root 3): vertex 0
// fully joint 0, vertex 1 fully joint `farJoint`, vertex 2 half and half (one weight per set when
// the second set is on). Joint 1 sits at x = 1 with inverse bind translate(-1, 0, 0).
std::string skinnedTriangle(const SkinFile& f) {
    BufferBuilder b;
    const int positions = b.add(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0});
    const int joints0 =
        f.jointType == 5121
            ? b.add(std::vector<uint8_t>{0, 0, 0, 0, f.farJoint, 0, 0, 0, 0, 0, 0, 0})
        : f.jointType == 5123
            ? b.add(std::vector<uint16_t>{0, 0, 0, 0, f.farJoint, 0, 0, 0, 0, 0, 0, 0})
            : b.add(std::vector<float>{0, 0, 0, 0, float(f.farJoint), 0, 0, 0, 0, 0, 0, 0});
    std::vector<float> w = {1, 0, 0, 0, 1, 0, 0, 0, f.secondSet ? 0.5f : 1.0f, 0, 0, 0};
    w.resize(size_t(f.weightCount) * 4);
    int weights0 = 0;
    if (f.weightType == 5126) {
        weights0 = b.add(w);
    } else {
        std::vector<uint8_t> wb;
        for (float v : w)
            wb.push_back(uint8_t(v * 255.0f + 0.5f));
        weights0 = b.add(wb);
    }
    const int joints1 = b.add(std::vector<uint16_t>{0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0});
    const int weights1 = b.add(std::vector<float>{0, 0, 0, 0, 0, 0, 0, 0, 0.5f, 0, 0, 0});
    std::vector<float> ibm(32, 0.0f);
    for (int m = 0; m < 2; ++m)
        for (int d = 0; d < 4; ++d)
            ibm[size_t(m * 16 + d * 5)] = 1.0f;
    ibm[16 + 12] = -1.0f; // joint 1: translate(-1, 0, 0)
    const int inverseBinds = b.add(ibm);
    if (f.sparseViews) {
        b.add(std::vector<uint8_t>{1});              // view 6: sparse index 1
        b.add(std::vector<float>{0.0f, 0.0f, 2.0f}); // view 7: its displacement
    }

    auto accessor = [](int view, int type, int count, const char* shape, bool normalized) {
        return "{\"bufferView\":" + std::to_string(view) +
               ",\"componentType\":" + std::to_string(type) +
               ",\"count\":" + std::to_string(count) + ",\"type\":\"" + shape + "\"" +
               (normalized ? ",\"normalized\":true" : "") + "}";
    };
    std::string accessors =
        "[" + accessor(positions, 5126, 3, "VEC3", false) + "," +
        accessor(joints0, f.jointType, 3, "VEC4", false) + "," +
        accessor(weights0, f.weightType, f.weightCount, "VEC4", f.weightType != 5126) + "," +
        accessor(joints1, 5123, 3, "VEC4", false) + "," +
        accessor(weights1, 5126, 3, "VEC4", false) + "," +
        accessor(inverseBinds, 5126, 2, "MAT4", false) + f.extraAccessors + "]";
    std::string attributes = "\"POSITION\":0,\"JOINTS_0\":1";
    if (f.weightsPresent)
        attributes += ",\"WEIGHTS_0\":2";
    if (f.secondSet)
        attributes += ",\"JOINTS_1\":3,\"WEIGHTS_1\":4";
    const std::string instancing =
        f.instancing.empty()
            ? ""
            : ",\"extensions\":{\"EXT_mesh_gpu_instancing\":{\"attributes\":" + f.instancing + "}}";
    return "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0,3]}],"
           "\"nodes\":[{\"mesh\":0,\"skin\":0" +
           instancing +
           "},{\"name\":\"joint0\"},{\"name\":\"joint1\",\"translation\":[1,0,0]},"
           "{\"children\":[1,2]}],"
           "\"skins\":[{\"joints\":[1,2],\"inverseBindMatrices\":5,\"skeleton\":3}],"
           "\"meshes\":[{\"primitives\":[{\"attributes\":{" +
           attributes + "}" + (f.targets.empty() ? "" : ",\"targets\":" + f.targets) +
           "}],\"weights\":[0.5]}],\"accessors\":" + accessors + ",\"bufferViews\":[" + b.views +
           "],\"buffers\":[{\"byteLength\":" + std::to_string(b.bytes.size()) +
           ",\"uri\":\"data:application/octet-stream;base64," + penumbra::encodeBase64(b.bytes) +
           "\"}]}";
}

std::optional<Scene> load(const std::string& json, LoadReport& report) {
    const std::vector<uint8_t> bytes(json.begin(), json.end());
    return loadGltfFromMemory(bytes, ".", "skin.gltf", report);
}

} // namespace

TEST_CASE("a skin with two JOINTS/WEIGHTS sets loads the values written in it") {
    LoadReport report;
    std::optional<Scene> scene = load(skinnedTriangle({}), report);
    REQUIRE_MESSAGE(scene, report.error);
    for (const std::string& w : report.warnings)
        CHECK(w.find("bind pose") == std::string::npos);
    REQUIRE(scene->skins.size() == 1);
    const Skin& skin = scene->skins[0];
    CHECK(skin.joints == std::vector<NodeId>{NodeId{1u}, NodeId{2u}});
    CHECK(skin.skeleton == NodeId{3u});
    CHECK(skin.inverseBindMatrices[1][3] == glm::dvec4(-1.0, 0.0, 0.0, 1.0));
    CHECK(scene->node(NodeId{0u}).skin == SkinId{0u});
    const Primitive& p = scene->meshes[0].primitives[0];
    REQUIRE(p.influenceSets == 2);
    REQUIRE(p.influences.size() == 6);
    CHECK(p.influences[1 * 2 + 0].joints == glm::uvec4(1, 0, 0, 0));
    CHECK(p.influences[2 * 2 + 0].weights.x == doctest::Approx(128.0 / 255.0)); // normalized 0.5
    CHECK(p.influences[2 * 2 + 1].joints.x == 1u);
    CHECK(p.influences[2 * 2 + 1].weights.x == 0.5f);
    // Joint 1's box holds vertices 1 and 2 (weight 0.5 in set 1), joint 0's vertices 0 and 2.
    REQUIRE(p.jointBounds.size() == 2);
    CHECK(p.jointBounds[0].min == glm::dvec3(0.0));
    CHECK(p.jointBounds[0].max == glm::dvec3(0.0, 1.0, 0.0));
    CHECK(p.jointBounds[1].min == glm::dvec3(0.0));
    CHECK(p.jointBounds[1].max == glm::dvec3(1.0, 1.0, 0.0));
}

TEST_CASE("skinned bounds follow the joints and not the mesh node") {
    LoadReport report;
    std::optional<Scene> scene = load(skinnedTriangle({}), report);
    REQUIRE_MESSAGE(scene, report.error);
    // Joint 1 lifted by 2: vertex 1 (only joint 1) goes to (1, 2, 0); vertex 2 (half) to
    // (0, 2, 0). The mesh node's own transform does not count.
    Transform joint1;
    joint1.translation = {1.0, 2.0, 0.0};
    scene->setTransform(NodeId{2u}, joint1);
    Transform farAway;
    farAway.translation = {100.0, 0.0, 0.0};
    scene->setTransform(NodeId{0u}, farAway);
    scene->update(0.0);
    const Aabb box = scene->nodeBounds(NodeId{0u});
    // Joint bounds: joint 0's box [0,0,0]-[0,1,0] as is, joint 1's [0,0,0]-[1,1,0] lifted by 2.
    CHECK(box.min == glm::dvec3(0.0, 0.0, 0.0));
    CHECK(box.max == glm::dvec3(1.0, 3.0, 0.0));
    // The exact box of the three posed vertices (0, 0, 0), (1, 2, 0) and (0, 2, 0): what
    // penumbra-info reports and a viewer frames, inside the conservative one.
    const Aabb exact = exactWorldBounds(*scene);
    // (Vertex 2's weights are normalized bytes, 128 / 255 and 127 / 255: y within 0.01 of 2.)
    CHECK(exact.min == glm::dvec3(0.0, 0.0, 0.0));
    CHECK(exact.max.x == doctest::Approx(1.0));
    CHECK(exact.max.y == doctest::Approx(2.0).epsilon(0.005));
    CHECK(exact.max.z == 0.0);
    CHECK(summarize(*scene).bounds.max == exact.max);
}

TEST_CASE("exact bounds of a skin 1e7 units away are its bounds at the origin, moved") {
    // Vertex 2's weights sum to 128/255 + 0.5 = 1.00196: composed in world space that excess
    // would move it by 0.00196 x 1e7 = 19 600 units. The renderer composes the joints relative
    // to the first joint (render/DrawList.cpp), where the excess scales a unit-sized offset,
    // and exactWorldBounds (which frames --camera -1) does the same.
    LoadReport report;
    std::optional<Scene> scene = load(skinnedTriangle({}), report);
    REQUIRE_MESSAGE(scene, report.error);
    scene->update(0.0);
    const Aabb near = exactWorldBounds(*scene);
    const glm::dvec3 offset(1e7, 5e6, -1e7);
    Transform far;
    far.translation = offset;
    scene->setTransform(NodeId{3u}, far); // the joints' root
    scene->update(0.0);
    const Aabb moved = exactWorldBounds(*scene);
    for (int a = 0; a < 3; ++a) {
        INFO("axis " << a);
        CHECK(moved.min[a] - offset[a] == doctest::Approx(near.min[a]).epsilon(1e-6));
        CHECK(moved.max[a] - offset[a] == doctest::Approx(near.max[a]).epsilon(1e-6));
    }
}

TEST_CASE("bad skins give their exact error") {
    struct Case {
        SkinFile file;
        std::string error;
    };
    SkinFile outOfRange;
    outOfRange.farJoint = 5;
    SkinFile fewWeights;
    fewWeights.weightCount = 2;
    SkinFile floatJoints;
    floatJoints.jointType = 5126;
    SkinFile signedWeights;
    signedWeights.weightType = 5120;
    SkinFile noWeights;
    noWeights.weightsPresent = false;
    const Case cases[] = {
        {outOfRange, "skin.gltf: node 0: mesh 0 primitive 0 JOINTS_0: vertex 1 uses joint 5, but "
                     "skin 0 has 2 joints"},
        {fewWeights, "skin.gltf: mesh 0 primitive 0 WEIGHTS_0: 2 elements, but POSITION has 3"},
        {floatJoints, "skin.gltf: mesh 0 primitive 0 JOINTS_0: componentType 5126 is not "
                      "unsigned byte or unsigned short"},
        {signedWeights, "skin.gltf: mesh 0 primitive 0 WEIGHTS_0: componentType 5120 is not "
                        "float or normalized unsigned byte/short"},
        {noWeights, "skin.gltf: mesh 0 primitive 0: JOINTS_0 has no WEIGHTS_0"},
    };
    for (const Case& c : cases) {
        LoadReport report;
        CHECK_FALSE(load(skinnedTriangle(c.file), report));
        CHECK(report.error == c.error);
    }
}

TEST_CASE("EXT_mesh_gpu_instancing: TRS per instance and counts that disagree are an error") {
    SkinFile f;
    // Accessor 6: two translations; 7: two normalized-short rotations; 8: one scale.
    f.extraAccessors = ",{\"bufferView\":5,\"byteOffset\":0,\"componentType\":5126,\"count\":2,"
                       "\"type\":\"VEC3\"},{\"bufferView\":5,\"byteOffset\":0,\"componentType\":"
                       "5122,\"normalized\":true,\"count\":2,\"type\":\"VEC4\"},{\"bufferView\":5,"
                       "\"byteOffset\":0,\"componentType\":5126,\"count\":1,\"type\":\"VEC3\"}";
    f.instancing = "{\"TRANSLATION\":6}";
    LoadReport report;
    std::optional<Scene> scene = load(skinnedTriangle(f), report);
    REQUIRE_MESSAGE(scene, report.error);
    const auto& instances = scene->node(NodeId{0u}).instances;
    REQUIRE(instances.size() == 2);
    // The inverse bind matrices' first 24 bytes: (1, 0, 0), (0, 0, 1).
    CHECK(instances[0][3] == glm::dvec4(1.0, 0.0, 0.0, 1.0));
    CHECK(instances[1][3] == glm::dvec4(0.0, 0.0, 1.0, 1.0));

    f.instancing = "{\"TRANSLATION\":6,\"SCALE\":8}";
    LoadReport bad;
    CHECK_FALSE(load(skinnedTriangle(f), bad));
    CHECK(bad.error == "skin.gltf: node 0 EXT_mesh_gpu_instancing SCALE: 1 instances, but "
                       "another attribute has 2");
}

TEST_CASE("a sparse morph target reads its few displaced vertices and the rest stay zero") {
    SkinFile f;
    // Accessor 6: three VEC3 displacements without a bufferView (all zero) and one sparse
    // entry: vertex 1 moves by (0, 0, 2).
    f.extraAccessors = ",{\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"sparse\":{"
                       "\"count\":1,\"indices\":{\"bufferView\":6,\"componentType\":5121},"
                       "\"values\":{\"bufferView\":7}}}";
    f.targets = "[{\"POSITION\":6}]";
    f.sparseViews = true;
    LoadReport report;
    std::optional<Scene> scene = load(skinnedTriangle(f), report);
    REQUIRE_MESSAGE(scene, report.error);
    const Primitive& p = scene->meshes[0].primitives[0];
    REQUIRE(p.targets.size() == 1);
    REQUIRE(p.targets[0].positions.size() == 3);
    CHECK(p.targets[0].positions[0] == glm::vec3(0.0f));
    CHECK(p.targets[0].positions[1] == glm::vec3(0.0f, 0.0f, 2.0f));
    CHECK(p.targets[0].positions[2] == glm::vec3(0.0f));
    CHECK(p.targetBounds[0].max == glm::dvec3(0.0, 0.0, 2.0));
    // The mesh's weight 0.5 is the node's (it has none of its own).
    CHECK(scene->node(NodeId{0u}).weights == std::vector<float>{0.5f});
}

TEST_CASE("previous morph weights follow the history rule of the world matrices") {
    Scene scene;
    Mesh mesh;
    Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    p.targets.resize(2);
    p.targets[0].positions = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    p.targets[1].positions = {{0, -1, 0}, {0, 0, 0}, {0, 0, 0}};
    p.bounds.extend(glm::dvec3(0.0));
    p.bounds.extend(glm::dvec3(1.0, 1.0, 0.0));
    computeDeformationBounds(p);
    mesh.primitives.push_back(p);
    scene.meshes.push_back(mesh);
    Node node;
    node.mesh = MeshId{0u};
    node.weights = {0.0f, 0.0f};
    const NodeId id = scene.addNode(node);
    REQUIRE(scene.finalize().empty());
    scene.update(0.0);
    CHECK(scene.previousWeights(id) == std::vector<float>{0.0f, 0.0f});
    const float w1[] = {0.5f, 2.0f};
    scene.setWeights(id, w1);
    scene.update(1.0);
    CHECK(scene.previousWeights(id) == std::vector<float>{0.0f, 0.0f});
    CHECK(scene.node(id).weights == std::vector<float>{0.5f, 2.0f});
    scene.update(2.0);
    CHECK(scene.previousWeights(id) == std::vector<float>{0.5f, 2.0f});
    const float w2[] = {1.0f, 0.0f};
    scene.setWeights(id, w2);
    scene.resetHistory(); // a cut: previous == current
    scene.update(3.0);
    CHECK(scene.previousWeights(id) == std::vector<float>{1.0f, 0.0f});
    // Bounds grow by the weighted displacements: target 0 lifts z by 1.
    const Aabb box = scene.nodeBounds(id);
    CHECK(box.min == glm::dvec3(0.0, 0.0, 1.0));
    CHECK(box.max == glm::dvec3(1.0, 1.0, 1.0));
    const float w3[] = {0.0f, -1.0f}; // a negative weight flips target 1's box: y grows by 1
    scene.setWeights(id, w3);
    CHECK(scene.nodeBounds(id).max == glm::dvec3(1.0, 2.0, 0.0));
}
