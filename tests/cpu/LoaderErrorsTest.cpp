// The loader on hand-made files: the good triangle loads with the facts written in it; every
// bad file gives its specific error (or warning) and no crash.

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {
const fs::path kData = PENUMBRA_TEST_DATA_DIR;

fs::path scratchFolder(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("penumbra-test-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void writeBytes(const fs::path& path, const std::vector<uint8_t>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

std::vector<uint8_t> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i)
        out.push_back(uint8_t(v >> (8 * i)));
}

// A GLB of the test triangle: its JSON with the buffer's uri removed, and triangle.bin as BIN.
std::vector<uint8_t> triangleGlb() {
    std::ifstream in(kData / "triangle.gltf");
    std::string json((std::istreambuf_iterator<char>(in)), {});
    const std::string uri = "\"uri\": \"triangle.bin\",";
    json.erase(json.find(uri), uri.size());
    while (json.size() % 4)
        json += ' ';
    std::vector<uint8_t> bin = readBytes(kData / "triangle.bin");
    while (bin.size() % 4)
        bin.push_back(0);
    std::vector<uint8_t> glb;
    put32(glb, 0x46546C67);
    put32(glb, 2);
    put32(glb, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
    put32(glb, uint32_t(json.size()));
    put32(glb, 0x4E4F534A);
    glb.insert(glb.end(), json.begin(), json.end());
    put32(glb, uint32_t(bin.size()));
    put32(glb, 0x004E4942);
    glb.insert(glb.end(), bin.begin(), bin.end());
    return glb;
}
} // namespace

TEST_CASE("the hand-made triangle loads with the facts written in it") {
    LoadReport report;
    auto scene = loadGltf(kData / "triangle.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(report.warnings.empty());
    CHECK(scene->nodeCount() == 1);
    CHECK(scene->triangleCount() == 1);
    REQUIRE(scene->meshes.size() == 1);
    const Primitive& p = scene->meshes[0].primitives[0];
    // No NORMAL in the file: flat normals are generated (glTF 3.7.2.1), +Z for this winding;
    // flat normals need unshared vertices, so the indices 0 1 2 are expanded.
    CHECK(p.indices.empty());
    REQUIRE(p.positions.size() == 3);
    CHECK(p.positions[1] == glm::vec3(1, 0, 0));
    CHECK(p.normalsGenerated);
    CHECK(p.normals[0] == glm::vec3(0, 0, 1));
    REQUIRE(scene->animations.size() == 1);
    CHECK(scene->animations[0].duration() == 2.0);
    scene->update(1.5);
    CHECK(scene->worldMatrix(NodeId{0u})[3].x == doctest::Approx(1.5));
}

TEST_CASE("each bad file gives its own error") {
    struct Case {
        const char* file;
        const char* message;
    };
    const Case cases[] = {
        {"version1.gltf", "asset.version is '1.0': only glTF 2.0 is supported"},
        {"required_extension.gltf",
         "requires extension EXT_made_up_required_extension, which Penumbra does not support"},
        {"accessor_past_view.gltf", "mesh 0 primitive 0 POSITION: accessor 0: "
                                    "byteOffset+count*stride (48) exceeds bufferView 0 (36 bytes)"},
        {"stride_too_small.gltf",
         "byteStride 4 of bufferView 0 is smaller than the element (12 bytes)"},
        {"index_out_of_range.gltf", "mesh 0 primitive 0: index 2 (element 2) >= vertex count 2"},
        {"uri_parent_escape.gltf",
         "buffer 0: refusing uri '../triangle.bin': '..' climbs out of the asset folder"},
        {"uri_deep_escape.gltf", "'..' climbs out of the asset folder"},
        {"uri_absolute.gltf", "refusing uri '/etc/passwd': absolute paths are not allowed"},
        {"uri_file_scheme.gltf", "URI scheme 'file:' is not allowed"},
        {"uri_http_scheme.gltf", "URI scheme 'https:' is not allowed"},
        {"bad_image_uri.gltf", "image 0: refusing uri '../../etc/hostname'"},
        {"missing_buffer.gltf", "bufferView 0: buffer 3 does not exist"},
        {"view_past_buffer.gltf",
         "bufferView 3: byteOffset+byteLength (456) exceeds buffer 0 (92 bytes)"},
        {"mesh_missing.gltf", "node 0: mesh 9 does not exist"},
        {"node_cycle.gltf", "node 0 is part of a parent/child cycle"},
        {"two_parents.gltf", "node 2 has two parents (node 0 and node 1)"},
        {"unsorted_times.gltf", "animation 0 sampler 0: key times are not increasing (key 2"},
        {"bad_base64.gltf", "buffer 0: data URI: invalid base64 character"},
        {"negative_count.gltf", "accessor 1: count is negative (-3)"},
        {"missing_file.gltf", "File not found : no_such_file.bin"},
        {"infinite_translation.gltf", "JSON error: number overflow parsing '1e999'"},
        {"syntax_error.gltf", "JSON syntax error: parse error at line 3, column 29"},
        {"not_gltf.glb", "not a GLB file (wrong magic)"},
        {"sparse_index_out_of_range.gltf",
         "POSITION: accessor 0: sparse index 7 (entry 0) >= count 3"},
        {"huge_count.gltf", "accessor 0: count 1000000000000 exceeds the limit of 268435456"},
        {"buffer_length_mismatch.gltf", "requestedBytes 200, but got 92"},
        {"nan_position.gltf", "mesh 0 primitive 0 POSITION: vertex 1 is not finite"},
        {"nan_key_time.gltf", "animation 0 sampler 0: key time 1 is not finite"},
        {"inf_key_value.gltf", "animation 0 sampler 0: output has a non-finite value"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.file);
        LoadReport report;
        const fs::path path = kData / "bad" / c.file;
        REQUIRE(fs::exists(path));
        CHECK_FALSE(loadGltf(path, report));
        CHECK_MESSAGE(report.error.find(c.message) != std::string::npos, report.error);
        // Every error names the file it is about.
        CHECK(report.error.rfind(path.string() + ": ", 0) == 0);
    }
}

TEST_CASE("an unknown optional extension is a warning and loading goes on") {
    LoadReport report;
    auto scene = loadGltf(kData / "bad" / "optional_extension.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] == "optional_extension.gltf: extension EXT_made_up_extension is "
                                "not supported and is ignored");
}

TEST_CASE("images that cannot be decoded or are too large are warnings and loading goes on") {
    struct Case {
        const char* file;
        const char* warning;
    };
    for (const Case& c : {Case{"image_huge.gltf", "image 0 (huge.png): 100000x100000 pixels "
                                                  "exceeds the limit of 268435456 pixels"},
                          Case{"image_garbage.gltf", "image 0 (garbage.png): cannot decode"}}) {
        CAPTURE(c.file);
        LoadReport report;
        auto scene = loadGltf(kData / "bad" / c.file, report);
        REQUIRE_MESSAGE(scene, report.error);
        REQUIRE(report.warnings.size() == 1);
        CHECK_MESSAGE(report.warnings[0].find(c.warning) != std::string::npos, report.warnings[0]);
        REQUIRE(scene->images.size() == 1);
        CHECK_FALSE(scene->images[0].decoded());
        CHECK(scene->triangleCount() == 1);
    }
}

TEST_CASE("a 100 000-deep node chain in a file loads, and the node limit refuses it") {
    const fs::path dir = scratchFolder("deep");
    const int depth = 100000;
    std::string nodes;
    for (int i = 0; i < depth; ++i)
        nodes += std::string(i ? "," : "") + "{\"translation\":[0,1,0]" +
                 (i + 1 < depth ? ",\"children\":[" + std::to_string(i + 1) + "]}" : "}");
    std::ofstream(dir / "deep.gltf") << R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],)"
                                     << R"("nodes":[)" << nodes << "]}";
    LoadReport report;
    auto scene = loadGltf(dir / "deep.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(scene->nodeCount() == size_t(depth));
    CHECK(scene->worldMatrix(NodeId{uint32_t(depth - 1)})[3].y == doctest::Approx(depth));

    LoadOptions limited;
    limited.limits.maxNodes = 1000;
    LoadReport refused;
    CHECK_FALSE(loadGltf(dir / "deep.gltf", refused, limited));
    CHECK(refused.error.find("100000 nodes exceed the limit of 1000") != std::string::npos);
}

TEST_CASE("loading from memory: same scene, messages carry the given name") {
    const std::vector<uint8_t> glb = triangleGlb();
    LoadReport report;
    auto scene = loadGltfFromMemory(glb, kData, "memory.glb", report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(scene->triangleCount() == 1);
    const std::vector<uint8_t> broken(glb.begin(), glb.begin() + 30);
    LoadReport bad;
    CHECK_FALSE(loadGltfFromMemory(broken, kData, "memory.glb", bad));
    CHECK(bad.error.rfind("memory.glb: GLB header says", 0) == 0);
}

TEST_CASE("GLB: the good container loads, every truncation and header fault is refused") {
    const fs::path dir = scratchFolder("glb");
    const std::vector<uint8_t> glb = triangleGlb();
    writeBytes(dir / "triangle.glb", glb);
    LoadReport ok;
    auto scene = loadGltf(dir / "triangle.glb", ok);
    REQUIRE_MESSAGE(scene, ok.error);
    CHECK(scene->triangleCount() == 1);

    uint32_t jsonLength;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    const size_t binHeader = 20 + jsonLength;
    struct Cut {
        size_t size;
        const char* message;
    };
    const Cut cuts[] = {
        {0, "GLB header is truncated (0 bytes, needs 12)"},
        {11, "GLB header is truncated"},
        {12, "GLB header says"},
        {20, "GLB header says"},
        {binHeader, "GLB header says"},
        {binHeader + 4, "GLB header says"},
        {glb.size() - 1, "(truncated)"},
    };
    for (const Cut& cut : cuts) {
        CAPTURE(cut.size);
        writeBytes(dir / "cut.glb", {glb.begin(), glb.begin() + long(cut.size)});
        LoadReport report;
        CHECK_FALSE(loadGltf(dir / "cut.glb", report));
        CHECK_MESSAGE(report.error.find(cut.message) != std::string::npos, report.error);
    }
    // A truncated file whose header length was patched to match: the chunk table is wrong.
    for (size_t size : {size_t(16), binHeader + 4, glb.size() - 4}) {
        CAPTURE(size);
        std::vector<uint8_t> patched(glb.begin(), glb.begin() + long(size));
        const uint32_t length = uint32_t(size);
        std::memcpy(patched.data() + 8, &length, 4);
        writeBytes(dir / "patched.glb", patched);
        LoadReport report;
        CHECK_FALSE(loadGltf(dir / "patched.glb", report));
        CHECK(report.error.find("GLB") != std::string::npos);
    }
    std::vector<uint8_t> v1 = glb;
    v1[4] = 1;
    writeBytes(dir / "v1.glb", v1);
    LoadReport report;
    CHECK_FALSE(loadGltf(dir / "v1.glb", report));
    CHECK(report.error.find("GLB version 1 is not supported (only 2)") != std::string::npos);
}

TEST_CASE("a symbolic link that points out of the asset folder is not followed") {
    const fs::path dir = scratchFolder("symlink");
    const fs::path outside = scratchFolder("symlink-outside");
    fs::copy_file(kData / "triangle.bin", outside / "triangle.bin");
    fs::copy_file(kData / "triangle.gltf", dir / "triangle.gltf");
    fs::create_symlink(outside / "triangle.bin", dir / "triangle.bin");
    LoadReport report;
    CHECK_FALSE(loadGltf(dir / "triangle.gltf", report));
    CHECK_MESSAGE(report.error.find("File not found : triangle.bin") != std::string::npos,
                  report.error);
}

TEST_CASE("limits are checked before allocating") {
    LoadOptions tight;
    tight.limits.maxAccessorElements = 2;
    LoadReport report;
    CHECK_FALSE(loadGltf(kData / "triangle.gltf", report, tight));
    CHECK(report.error.find("accessor 0: count 3 exceeds the limit of 2") != std::string::npos);

    LoadOptions tinyFiles;
    tinyFiles.limits.maxFileBytes = 100;
    LoadReport big;
    CHECK_FALSE(loadGltf(kData / "triangle.gltf", big, tinyFiles));
    CHECK(big.error.find("bytes exceed the limit of 100") != std::string::npos);

    LoadReport missing;
    CHECK_FALSE(loadGltf(kData / "no-such-file.gltf", missing));
    CHECK(missing.error.find("no-such-file.gltf: file not found") != std::string::npos);
}

TEST_CASE("integer and normalized attributes in one interleaved view (KHR_mesh_quantization)") {
    LoadReport report;
    auto scene = loadGltf(kData / "quantized_interleaved.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    const Primitive& p = scene->meshes[0].primitives[0];
    // SHORT positions are plain integers; the node's 0.01 scale brings them to metres.
    CHECK(p.positions[1] == glm::vec3(100, 0, 0));
    CHECK(scene->worldBounds().max.y == doctest::Approx(2.0));
    // BYTE normalized: c / 127, with -128 clamped to -1.
    CHECK(p.normals[0] == glm::vec3(0, 0, 1));
    CHECK(p.normals[1] == glm::vec3(-1, 0, 0));
    CHECK(p.normals[2] == glm::vec3(0, -1, 0));
    // UNSIGNED_BYTE normalized: c / 255.
    CHECK(p.texcoords[0][1].x == 1.0f);
    CHECK(p.texcoords[0][1].y == doctest::Approx(0.2f));
    // UNSIGNED_SHORT normalized: c / 65535.
    CHECK(p.colors[0] == glm::vec4(1, 0, 0, 1));
    CHECK(p.colors[1].a == doctest::Approx(32768.0 / 65535.0));
}
