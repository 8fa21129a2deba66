// Files glTF Transform writes, committed in tests/data/pipeline with the commands that made
// them (its README): a Draco file whose decoded positions pass the declared min/max by less
// than one quantization step and whose one accessor is both POSITION and COLOR_0 of a
// primitive (BoxVertexColors through `optimize --compress draco`), and a quantized
// (KHR_mesh_quantization) morph mesh whose min/max are the stored integers. Each loads with
// the values of its input, and variants give the exact errors.

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace penumbra;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {
const fs::path kPipeline = fs::path(PENUMBRA_TEST_DATA_DIR) / "pipeline";

std::vector<uint8_t> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

uint32_t get32(const std::vector<uint8_t>& b, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
void put32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i)
        out.push_back(uint8_t(v >> (8 * i)));
}

// A GLB of two chunks (JSON, BIN) taken apart, and put back together.
struct Glb {
    json doc;
    std::vector<uint8_t> bin;

    explicit Glb(const std::vector<uint8_t>& bytes) {
        const uint32_t jsonLength = get32(bytes, 12);
        doc = json::parse(bytes.begin() + 20, bytes.begin() + 20 + jsonLength);
        const size_t binAt = 20 + jsonLength;
        bin.assign(bytes.begin() + long(binAt + 8),
                   bytes.begin() + long(binAt + 8 + get32(bytes, binAt)));
    }
    std::vector<uint8_t> bytes() const {
        std::string text = doc.dump();
        while (text.size() % 4)
            text.push_back(' ');
        std::vector<uint8_t> out;
        put32(out, 0x46546C67);
        put32(out, 2);
        put32(out, uint32_t(12 + 8 + text.size() + 8 + bin.size()));
        put32(out, uint32_t(text.size()));
        put32(out, 0x4E4F534A);
        out.insert(out.end(), text.begin(), text.end());
        put32(out, uint32_t(bin.size()));
        put32(out, 0x004E4942);
        out.insert(out.end(), bin.begin(), bin.end());
        return out;
    }
};

struct Loaded {
    std::optional<Scene> scene;
    LoadReport report;
};
Loaded load(const Glb& glb) {
    Loaded l;
    l.scene = loadGltfFromMemory(glb.bytes(), kPipeline, "variant.glb", l.report);
    return l;
}

// The input's vertex nearest to `v`, and its distance (per component, the largest).
double distanceToNearest(const glm::vec3& v, const std::vector<glm::vec3>& inputs) {
    double best = 1e30;
    for (const auto& in : inputs)
        best = std::min(best, double(glm::max(glm::max(std::abs(v.x - in.x), std::abs(v.y - in.y)),
                                              std::abs(v.z - in.z))));
    return best;
}

// The quad of draco-input.gltf's mesh 0 and the coloured quad of its mesh 1.
const std::vector<glm::vec3> kQuad = {{-0.5f, 0, 0}, {0.5f, 0, 0}, {0.5f, 2, 0}, {-0.5f, 2, 0}};
const std::vector<glm::vec3> kColoured = {
    {0.1f, 0.2f, 0.3f}, {0.9f, 0.2f, 0.3f}, {0.9f, 0.7f, 0.3f}, {0.1f, 0.7f, 0.6f}};
// glTF Transform's Draco defaults: 14 position bits and 8 colour bits over the largest extent.
const double kQuadStep = 2.0 / 16383;     // the quad's range is 2 (y from 0 to 2)
const double kColouredStep = 0.8 / 16383; // x from 0.1 to 0.9
const double kColourStep = 0.8 / 255;
} // namespace

TEST_CASE("glTF Transform's Draco output loads with positions within one grid step") {
    LoadReport report;
    const auto scene = loadGltf(kPipeline / "draco.glb", report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(report.warnings.empty());
    REQUIRE(scene->meshes.size() == 3);

    // The quad: every decoded vertex within half a step of an input vertex; x = 0.5 became
    // 8192 steps of 2/16383 from -0.5, past the declared max 0.5 (which is what loads now).
    for (int m : {0, 2}) {
        CAPTURE(m);
        const Primitive& quad = scene->meshes[size_t(m)].primitives[0];
        REQUIRE(quad.positions.size() == 4);
        float maxX = -1;
        for (const auto& v : quad.positions) {
            CHECK(distanceToNearest(v, kQuad) <= kQuadStep / 2 + 1e-7);
            maxX = std::max(maxX, v.x);
        }
        CHECK(maxX == float(8192 * kQuadStep - 0.5));
        CHECK(maxX > 0.5f);
        CHECK(quad.bounds.min == glm::dvec3(-0.5, 0, 0)); // the declared box
        CHECK(quad.bounds.max == glm::dvec3(0.5, 2, 0));
        CHECK(quad.triangleCount() == 2);
    }

    // One accessor is POSITION and COLOR_0: each gets what its Draco attribute decodes,
    // positions on a 14-bit grid and colours on an 8-bit one, vertex by vertex from the same
    // input vertex.
    const Primitive& coloured = scene->meshes[1].primitives[0];
    REQUIRE(coloured.positions.size() == 4);
    REQUIRE(coloured.colors.size() == 4);
    bool differ = false;
    for (size_t i = 0; i < 4; ++i) {
        CAPTURE(i);
        CHECK(distanceToNearest(coloured.positions[i], kColoured) <= kColouredStep / 2 + 1e-7);
        const glm::vec3 rgb(coloured.colors[i]);
        CHECK(distanceToNearest(rgb, kColoured) <= kColourStep / 2 + 1e-6);
        CHECK(std::abs(rgb.x - coloured.positions[i].x) <= kColourStep / 2 + kColouredStep);
        CHECK(std::abs(rgb.y - coloured.positions[i].y) <= kColourStep / 2 + kColouredStep);
        CHECK(std::abs(rgb.z - coloured.positions[i].z) <= kColourStep / 2 + kColouredStep);
        CHECK(coloured.colors[i].w == 1.0f);
        differ = differ || rgb != coloured.positions[i];
    }
    CHECK(differ); // the colours really are a second decoding, not the positions again
}

TEST_CASE("Draco: the min/max check allows one grid step and no more with the exact error") {
    Glb glb(readBytes(kPipeline / "draco.glb"));
    // Accessor 1 is the quad's POSITION. The allowance is one step, 2/16383 = 0.000122078,
    // plus 1e-5 of the extent 2: 0.000142078. The decoded x of 0.500061 is past 0.49995 by
    // less than that, and past 0.4999 by more.
    glb.doc["accessors"][1]["max"][0] = 0.49995;
    const Loaded within = load(glb);
    CHECK_MESSAGE(within.scene, within.report.error);
    glb.doc["accessors"][1]["max"][0] = 0.4999;
    const Loaded outside = load(glb);
    CHECK_FALSE(outside.scene);
    CHECK(outside.report.error ==
          "variant.glb: mesh 0 primitive 0 POSITION: accessor 1: element 2 (0.500061, 2, 0) is "
          "outside the declared min [-0.5, 0, 0] / max [0.4999, 2, 0] (allowing 0.000122078, "
          "one step of the Draco quantization grid)");
}

TEST_CASE("Draco: an accessor two primitives decode is shared when equal and copied when not") {
    const Glb original(readBytes(kPipeline / "draco.glb"));
    LoadReport report;
    const auto reference = loadGltf(kPipeline / "draco.glb", report);
    REQUIRE_MESSAGE(reference, report.error);
    const Primitive& quad = reference->meshes[0].primitives[0];
    const Primitive& coloured = reference->meshes[1].primitives[0];

    // Mesh 2 made mesh 0's primitive exactly (its accessors and its stream): both get the data.
    Glb same = original;
    same.doc["meshes"][2]["primitives"][0] = original.doc["meshes"][0]["primitives"][0];
    const Loaded shared = load(same);
    REQUIRE_MESSAGE(shared.scene, shared.report.error);
    CHECK(shared.scene->meshes[0].primitives[0].positions == quad.positions);
    CHECK(shared.scene->meshes[2].primitives[0].positions == quad.positions);
    CHECK(shared.scene->meshes[2].primitives[0].indices == quad.indices);

    // Mesh 2 reads mesh 0's accessors from the coloured mesh's stream: each primitive gets
    // what its own stream decodes (mesh 2 a copy of the accessors).
    Glb other = original;
    json& prim = other.doc["meshes"][2]["primitives"][0];
    prim["attributes"] = {{"POSITION", 1}, {"NORMAL", 2}}; // mesh 0's accessors
    prim["indices"] = 0;
    prim["extensions"]["KHR_draco_mesh_compression"] =
        original.doc["meshes"][1]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];
    prim["extensions"]["KHR_draco_mesh_compression"]["attributes"].erase("COLOR_0");
    const Loaded outOfBounds = load(other);
    // The copy is checked against the declared bounds, with its own stream's grid step
    // (0.8/16383), and named as the file's accessor 1.
    CHECK(outOfBounds.report.error ==
          "variant.glb: mesh 2 primitive 0 POSITION: accessor 1: element 2 (0.9, 0.699982, 0.3) "
          "is outside the declared min [-0.5, 0, 0] / max [0.5, 2, 0] (allowing 4.88311e-05, one "
          "step of the Draco quantization grid)");
    other.doc["accessors"][1]["min"] = {-0.5, 0, 0};
    other.doc["accessors"][1]["max"] = {0.9, 2, 0.6};
    const Loaded copied = load(other);
    REQUIRE_MESSAGE(copied.scene, copied.report.error);
    CHECK(copied.scene->meshes[0].primitives[0].positions == quad.positions);
    CHECK(copied.scene->meshes[2].primitives[0].positions == coloured.positions);
    CHECK(copied.scene->meshes[2].primitives[0].indices == coloured.indices);
}

TEST_CASE("glTF Transform's quantized morph mesh loads with its input's positions and targets") {
    LoadReport report;
    auto scene = loadGltf(kPipeline / "quantized-morph.glb", report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(report.warnings.empty());
    // morph-input.gltf's quad and targets; glTF Transform stored them as normalized shorts on
    // a 14-bit grid over [-1, 1] and moved the quad by the node's translation.
    const std::vector<glm::vec3> quad = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    const std::vector<glm::vec3> target0 = {{0, 0, 0}, {0, 0, 0}, {0, 0.5f, 0.3f}, {0, 0, 0}};
    const std::vector<glm::vec3> target1 = {{-0.4f, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, -0.2f}};
    const double grid = 2.0 / 16383;
    scene->updateWorldTransforms();
    const glm::dmat4 world = scene->worldMatrix(NodeId{0u});
    const Primitive& p = scene->meshes[0].primitives[0];
    REQUIRE(p.positions.size() == 4);
    REQUIRE(p.targets.size() == 2);
    for (size_t i = 0; i < 4; ++i) {
        CAPTURE(i);
        const glm::dvec3 w = glm::dvec3(world * glm::dvec4(glm::dvec3(p.positions[i]), 1.0));
        const glm::dvec3 in(quad[i]);
        CHECK(glm::length(w - in) <= grid);
        CHECK(glm::length(glm::dvec3(p.targets[0].positions[i]) - glm::dvec3(target0[i])) <= grid);
        CHECK(glm::length(glm::dvec3(p.targets[1].positions[i]) - glm::dvec3(target1[i])) <= grid);
    }
    // The declared min/max [-32767, -32767, -3276] / [32767, 32767, -3276] as the positions.
    CHECK(p.bounds.min == glm::dvec3(-1, -1, double(-3276 / 32767.0f)));
    CHECK(p.bounds.max == glm::dvec3(1, 1, double(-3276 / 32767.0f)));
}
