// Strips, fans and loops as lists (scenegraph/PrimitiveTopology.h), the lists worked out by hand
// from glTF 2.0, 3.7.2.1, and what the loader does with too few or leftover elements.

#include "scenegraph/PrimitiveTopology.h"
#include "scenegraph/DataUri.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <string>

using namespace penumbra;
using Indices = std::vector<uint32_t>;

TEST_CASE("line strips and loops become segment lists, the loop closed by its last segment") {
    CHECK(lineStripToList(Indices{2, 4, 6}) == Indices{2, 4, 4, 6});
    CHECK(lineStripToList(Indices{7, 3}) == Indices{7, 3});
    CHECK(lineStripToList(Indices{7}).empty());
    CHECK(lineStripToList(Indices{}).empty());
    CHECK(lineLoopToList(Indices{5, 7, 9}) == Indices{5, 7, 7, 9, 9, 5});
    CHECK(lineLoopToList(Indices{0, 1, 2, 3}) == Indices{0, 1, 1, 2, 2, 3, 3, 0});
    // Two vertices: there and back, as GL draws a two-vertex loop.
    CHECK(lineLoopToList(Indices{4, 8}) == Indices{4, 8, 8, 4});
    CHECK(lineLoopToList(Indices{3}).empty());
}

TEST_CASE("triangle strips and fans become triangle lists in the specification's order") {
    // Strip triangle i = {v_i, v_i+(1+i%2), v_i+(2-i%2)}: odd triangles swap their last two.
    CHECK(triangleStripToList(Indices{0, 1, 2, 3, 4, 5}) ==
          Indices{0, 1, 2, 1, 3, 2, 2, 3, 4, 3, 5, 4});
    CHECK(triangleStripToList(Indices{9, 8, 7}) == Indices{9, 8, 7});
    CHECK(triangleStripToList(Indices{9, 8}).empty());
    // Fan triangle i = {v_i+1, v_i+2, v_0}.
    CHECK(triangleFanToList(Indices{0, 1, 2, 3, 4}) == Indices{1, 2, 0, 2, 3, 0, 3, 4, 0});
    CHECK(triangleFanToList(Indices{6, 5, 4}) == Indices{5, 4, 6});
    CHECK(triangleFanToList(Indices{6, 5}).empty());
}

TEST_CASE("every triangle of a strip keeps the first one's winding") {
    // A strip zigzagging along x: v_2k = (k, 1), v_2k+1 = (k, 0). Its first triangle (0,1) (0,0)
    // (1,1) is counter-clockwise; a list that did not swap the odd triangles would turn every
    // second one clockwise.
    std::vector<glm::vec2> corners;
    Indices order;
    for (uint32_t k = 0; k < 4; ++k) {
        corners.push_back({float(k), 1.0f});
        corners.push_back({float(k), 0.0f});
        order.push_back(2 * k);
        order.push_back(2 * k + 1);
    }
    const Indices list = triangleStripToList(order);
    REQUIRE(list.size() == 3 * 6);
    for (size_t t = 0; t < 6; ++t) {
        CAPTURE(t);
        const glm::vec2 a = corners[list[3 * t]], b = corners[list[3 * t + 1]],
                        c = corners[list[3 * t + 2]];
        const float twiceArea = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        CHECK(twiceArea == 1.0f); // counter-clockwise, unit squares halved
    }
}

namespace {

// One primitive of `mode` over vertexCount vertices (i, i % 2, 0), with `indices` (uint32) or
// none, in one data-URI buffer.
std::string primitiveJson(int mode, size_t vertexCount, const Indices& indices, bool indexed) {
    std::vector<uint8_t> bytes;
    auto append = [&](const void* data, size_t size) {
        const auto* b = static_cast<const uint8_t*>(data);
        bytes.insert(bytes.end(), b, b + size);
    };
    for (size_t i = 0; i < vertexCount; ++i) {
        const float v[3] = {float(i), float(i % 2), 0.0f};
        append(v, sizeof v);
    }
    const size_t positionBytes = bytes.size();
    append(indices.data(), indices.size() * sizeof(uint32_t));
    nlohmann::json doc = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"mode", mode}}}}}}},
        {"buffers",
         {{{"byteLength", bytes.size()},
           {"uri", "data:application/octet-stream;base64," + encodeBase64(bytes)}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positionBytes}},
          {{"buffer", 0},
           {"byteOffset", positionBytes},
           {"byteLength", indices.size() * sizeof(uint32_t)}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", vertexCount},
           {"type", "VEC3"},
           {"min", {0.0, 0.0, 0.0}},
           {"max",
            {double(vertexCount > 0 ? vertexCount - 1 : 0), vertexCount > 1 ? 1.0 : 0.0, 0.0}}},
          {{"bufferView", 1},
           {"componentType", 5125},
           {"count", indices.size()},
           {"type", "SCALAR"}}}},
    };
    if (indexed)
        doc["meshes"][0]["primitives"][0]["indices"] = 1;
    return doc.dump();
}

std::optional<Scene> load(const std::string& json, LoadReport& report) {
    const std::vector<uint8_t> bytes(json.begin(), json.end());
    return loadGltfFromMemory(bytes, ".", "modes.gltf", report);
}

} // namespace

TEST_CASE("a list's incomplete last line or triangle is dropped with a warning") {
    struct Case {
        int mode;
        size_t vertices;
        bool indexed;
        Indices stored;  // the file's indices
        Indices indices; // the primitive's afterwards (before flat normals unshare triangles)
        const char* warning;
    };
    const Case cases[] = {
        {1,
         3,
         true,
         {2, 0, 1},
         {2, 0},
         "LINES with 3 elements, not a multiple of 2; the last element is dropped"},
        {1,
         5,
         false,
         {},
         {0, 1, 2, 3},
         "LINES with 5 elements, not a multiple of 2; the last element is dropped"},
        {4,
         5,
         false,
         {},
         {0, 1, 2},
         "TRIANGLES with 5 elements, not a multiple of 3; the last 2 elements are dropped"},
        {4,
         4,
         true,
         {3, 1, 2, 0},
         {3, 1, 2},
         "TRIANGLES with 4 elements, not a multiple of 3; the last element is dropped"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.warning);
        LoadReport report;
        const auto scene = load(primitiveJson(c.mode, c.vertices, c.stored, c.indexed), report);
        REQUIRE_MESSAGE(scene, report.error);
        REQUIRE(scene->meshes[0].primitives.size() == 1);
        const Primitive& p = scene->meshes[0].primitives[0];
        if (c.mode == 4) {
            // No NORMAL: flat normals unshare the kept triangle's corners in list order.
            REQUIRE(p.positions.size() == 3);
            for (size_t i = 0; i < 3; ++i)
                CHECK(p.positions[i] == glm::vec3(float(c.indices[i]), float(c.indices[i] % 2), 0));
            CHECK(p.triangleCount() == 1);
        } else {
            CHECK(p.indices == c.indices);
        }
        REQUIRE(report.warnings.size() == 1);
        CHECK(report.warnings[0] == std::string("modes.gltf: mesh 0 primitive 0: ") + c.warning);
    }
}

TEST_CASE("a primitive with too few elements for one point, line or triangle is skipped") {
    struct Case {
        int mode;
        size_t vertices;
        Indices stored;
        const char* warning;
    };
    const Case cases[] = {
        {1, 1, {0}, "LINES with 1 element has no line"},
        {3, 2, {1}, "LINE_STRIP with 1 element has no line"},
        {2, 2, {0}, "LINE_LOOP with 1 element has no line"},
        {4, 3, {0, 1}, "TRIANGLES with 2 elements has no triangle"},
        {5, 3, {0, 2}, "TRIANGLE_STRIP with 2 elements has no triangle"},
        {6, 3, {2, 1}, "TRIANGLE_FAN with 2 elements has no triangle"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.warning);
        LoadReport report;
        const auto scene = load(primitiveJson(c.mode, c.vertices, c.stored, true), report);
        REQUIRE_MESSAGE(scene, report.error);
        CHECK(scene->meshes[0].primitives.empty());
        CHECK(scene->meshes[0].bounds.empty());
        REQUIRE(report.warnings.size() == 1);
        CHECK(report.warnings[0] == std::string("modes.gltf: mesh 0 primitive 0: ") + c.warning +
                                        "; the primitive is skipped");
    }
}

TEST_CASE("a non-indexed line loop and strip draw their vertices in order, the loop closed") {
    LoadReport report;
    const auto loop = load(primitiveJson(2, 4, {}, false), report);
    REQUIRE_MESSAGE(loop, report.error);
    CHECK(loop->meshes[0].primitives[0].indices == Indices{0, 1, 1, 2, 2, 3, 3, 0});
    const auto strip = load(primitiveJson(3, 3, {}, false), report);
    REQUIRE_MESSAGE(strip, report.error);
    CHECK(strip->meshes[0].primitives[0].indices == Indices{0, 1, 1, 2});
    CHECK(report.warnings.empty());
}
