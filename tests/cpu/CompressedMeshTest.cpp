// Compressed meshes: the files in tests/data/compressed/ (made by tools/compress_gltf from
// grid.gltf) decode to the vertices and indices of their uncompressed source, and hostile
// streams or unsupported codec features are refused with a message that names where.

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {
const fs::path kCompressed = fs::path(PENUMBRA_TEST_DATA_DIR) / "compressed";

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

Primitive loadPrimitive(const fs::path& path) {
    LoadReport report;
    auto scene = loadGltf(path, report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(report.warnings.empty());
    REQUIRE(scene->meshes.size() == 1);
    REQUIRE(scene->meshes[0].primitives.size() == 1);
    return scene->meshes[0].primitives[0];
}

// The load error for `json` (a variant of a file in kCompressed), or "" when it loads.
std::string errorFor(const std::string& json) {
    const std::vector<uint8_t> bytes(json.begin(), json.end());
    LoadReport report;
    const std::optional<Scene> scene =
        loadGltfFromMemory(bytes, kCompressed, "variant.gltf", report);
    CHECK(scene.has_value() == report.error.empty()); // a scene exactly when there is no error
    return report.error;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, from);
    return text.replace(at, from.size(), to);
}

std::vector<uint32_t> rotatedToSmallest(std::vector<uint32_t> indices) {
    for (size_t t = 0; t + 2 < indices.size(); t += 3)
        std::rotate(indices.begin() + long(t),
                    std::min_element(indices.begin() + long(t), indices.begin() + long(t) + 3),
                    indices.begin() + long(t) + 3);
    return indices;
}

// Draco reorders vertices and triangles (and may rotate a triangle's corners, keeping its
// winding): compare triangles as sets of corners, each rotated to start at its smallest.
using Corner = std::array<float, 8>;
using Triangle = std::array<Corner, 3>;
std::vector<Triangle> triangles(const Primitive& p) {
    std::vector<Triangle> out;
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        Triangle tri;
        for (size_t c = 0; c < 3; ++c) {
            const uint32_t v = p.indices[t + c];
            tri[c] = {p.positions[v].x, p.positions[v].y, p.positions[v].z,    p.normals[v].x,
                      p.normals[v].y,   p.normals[v].z,   p.texcoords[0][v].x, p.texcoords[0][v].y};
        }
        std::rotate(tri.begin(), std::min_element(tri.begin(), tri.end()), tri.end());
        out.push_back(tri);
    }
    std::sort(out.begin(), out.end());
    return out;
}
} // namespace

TEST_CASE("Draco: the grid decodes to exactly the source's triangles (edgebreaker, sequential)") {
    const Primitive source = loadPrimitive(kCompressed / "grid.gltf");
    for (const char* file : {"grid-draco.gltf", "grid-draco-sequential.gltf"}) {
        CAPTURE(file);
        const Primitive draco = loadPrimitive(kCompressed / file);
        CHECK(draco.vertexCount() == source.vertexCount());
        CHECK(draco.indices.size() == source.indices.size());
        CHECK(triangles(draco) == triangles(source)); // lossless: encoded without quantization
        CHECK(draco.bounds.min == source.bounds.min);
        CHECK(draco.bounds.max == source.bounds.max);
    }
}

TEST_CASE("meshopt: the grid decodes to the source's vertices and indices, EXT and KHR") {
    const Primitive source = loadPrimitive(kCompressed / "grid.gltf");
    const std::string ext = readText(kCompressed / "grid-meshopt.gltf");
    std::string khr = ext;
    for (size_t at; (at = khr.find("EXT_meshopt_compression")) != std::string::npos;)
        khr.replace(at, 23, "KHR_meshopt_compression");
    for (const std::string& json : {ext, khr}) {
        const std::vector<uint8_t> bytes(json.begin(), json.end());
        LoadReport report;
        auto scene = loadGltfFromMemory(bytes, kCompressed, "grid-meshopt.gltf", report);
        REQUIRE_MESSAGE(scene, report.error);
        const Primitive& p = scene->meshes[0].primitives[0];
        // The codecs are lossless and keep the order; the index codec may rotate a
        // triangle's corners (keeping its winding).
        CHECK(rotatedToSmallest(p.indices) == rotatedToSmallest(source.indices));
        CHECK(p.positions == source.positions);
        CHECK(p.texcoords[0] == source.texcoords[0]);
        // NORMAL went through the exponential filter with 16-bit mantissas.
        REQUIRE(p.normals.size() == source.normals.size());
        for (size_t v = 0; v < p.normals.size(); ++v)
            CHECK(glm::length(p.normals[v] - source.normals[v]) < 1e-4f);
    }
}

TEST_CASE("hostile or unsupported compressed data is refused with where and why") {
    const std::string draco = readText(kCompressed / "grid-draco.gltf");
    const std::string meshopt = readText(kCompressed / "grid-meshopt.gltf");
    struct Case {
        std::string json;
        const char* message;
    };
    // The files are written by nlohmann::json with sorted keys and one space per level, so
    // the first match of each pattern is the one named in its message.
    const Case cases[] = {
        {replaced(draco, "\"byteLength\": 352", "\"byteLength\": 20"),
         "mesh 0 primitive 0 KHR_draco_mesh_compression bufferView 0: the Draco stream does "
         "not decode ("},
        {replaced(draco, "\"NORMAL\": 0,", "\"NORMAL\": 7,"),
         "mesh 0 primitive 0 KHR_draco_mesh_compression NORMAL: the Draco stream has no "
         "attribute with id 7"},
        {replaced(draco, "\"count\": 24", "\"count\": 21"),
         "mesh 0 primitive 0 KHR_draco_mesh_compression bufferView 0: the Draco stream "
         "declares 8 faces (24 indices), but indices accessor 3 has count 21"},
        {replaced(draco, "\"count\": 9,\n   \"max\"", "\"count\": 10,\n   \"max\""),
         "mesh 0 primitive 0 KHR_draco_mesh_compression: accessor 1 (NORMAL) has count 9, "
         "accessor 0 (POSITION) has count 10 (the attributes of a Draco primitive share one "
         "count)"},
        {replaced(meshopt, "\"byteLength\": 103", "\"byteLength\": 40"),
         "bufferView 0 EXT_meshopt_compression: the compressed stream (40 bytes) is too short "
         "for count 9 (ATTRIBUTES needs at least 45 bytes)"},
        {replaced(meshopt, "\"byteLength\": 103", "\"byteLength\": 50"),
         "bufferView 0 EXT_meshopt_compression: the compressed stream does not decode "
         "(meshoptimizer error -"},
        {replaced(meshopt, "\"filter\": \"EXPONENTIAL\"", "\"filter\": \"COLOR\""),
         "bufferView 1 EXT_meshopt_compression: filter COLOR is not supported (the "
         "meshoptimizer 0.18 decoder has no color filter; it needs 0.23 or later)"},
        {replaced(meshopt, "\"filter\": \"EXPONENTIAL\"", "\"filter\": \"QUATERNION\""),
         "bufferView 1 EXT_meshopt_compression: byteStride 12 is not allowed with filter "
         "QUATERNION"},
        {replaced(meshopt, "\"count\": 9,\n     \"mode\": \"ATTRIBUTES\"",
                  "\"count\": 90,\n     \"mode\": \"ATTRIBUTES\""),
         "bufferView 0 EXT_meshopt_compression: count * byteStride (1080) exceeds the "
         "bufferView's byteLength 108"},
        {replaced(meshopt, "\"mode\": \"TRIANGLES\"", "\"mode\": \"STRIPS\""),
         "bufferView 3 EXT_meshopt_compression: unknown mode 'STRIPS'"},
        {replaced(meshopt, "\"byteLength\": 103,\n     \"byteOffset\": 0,",
                  "\"byteLength\": 103,\n     \"byteOffset\": 4000,"),
         "bufferView 0 EXT_meshopt_compression: byteOffset+byteLength (4103) exceeds buffer 0"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.message);
        const std::string error = errorFor(c.json);
        CHECK_MESSAGE(error.find(c.message) != std::string::npos, error);
    }
}

TEST_CASE("meshopt: a vertex stream of codec version 1 is refused as unsupported") {
    // Version 1 streams start with 0xA1; libmeshoptimizer 0.18 reads 0xA0 only. Patch the
    // first stream's header byte in the base64 data (its first character 'o' encodes 0xA0's
    // top six bits; "oQ" starts 0xA1).
    std::string meshopt = readText(kCompressed / "grid-meshopt.gltf");
    const std::string prefix = "base64,";
    const size_t at = meshopt.find(prefix) + prefix.size();
    REQUIRE(meshopt.compare(at, 2, "oA") == 0);
    meshopt[at + 1] = 'Q';
    CHECK(errorFor(meshopt).find("bufferView 0 EXT_meshopt_compression: vertex codec version 1 "
                                 "is not supported") != std::string::npos);
}

TEST_CASE("decoded data counts against the file-size limit") {
    // The fallback buffer is declared, never allocated; a file can claim huge views in it.
    // Here two views of 60000 bytes each against a limit of 100000.
    std::string json = readText(kCompressed / "grid-meshopt.gltf");
    json = replaced(json, "\"buffer\": 1,\n   \"byteLength\": 108,\n   \"byteOffset\": 0,",
                    "\"buffer\": 1,\n   \"byteLength\": 60000,\n   \"byteOffset\": 0,");
    json = replaced(json, "\"buffer\": 1,\n   \"byteLength\": 108,\n   \"byteOffset\": 108,",
                    "\"buffer\": 1,\n   \"byteLength\": 60000,\n   \"byteOffset\": 108,");
    json = replaced(json, "\"byteLength\": 336", "\"byteLength\": 90000");
    const std::vector<uint8_t> bytes(json.begin(), json.end());
    LoadOptions tight;
    tight.limits.maxFileBytes = 100000;
    LoadReport report;
    CHECK_FALSE(loadGltfFromMemory(bytes, kCompressed, "grid-meshopt.gltf", report, tight));
    CHECK_MESSAGE(report.error.find("bufferView 1 EXT_meshopt_compression: decoded data (120000 "
                                    "bytes in all) exceeds the limit of 100000") !=
                      std::string::npos,
                  report.error);
}
