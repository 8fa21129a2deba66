// The loader against the glTF-Validator's rules: every file the spec allows loads (a buffer
// without a uri, accessors without a bufferView, data URIs of any media type or percent-encoded,
// trailing bytes after a GLB, a BOM in a .gltf, integers written as 3.0, unknown light types,
// a yfov of pi or more, unused accessors of unknown types, normalized positions on their
// min/max, sparse accessors wherever accessors go), and the errors a renderer must catch before
// it draws are refused with an exact message (unresolved references, out-of-bounds POSITION
// data, invalid byteStride, GLB chunk errors, a BOM in a GLB). The files of tests/data/valid
// are valid by the validator (their README says what each holds).

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace penumbra;
using json = nlohmann::json;
namespace fs = std::filesystem;

namespace {
const fs::path kData = PENUMBRA_TEST_DATA_DIR;

std::string readText(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void put32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i)
        out.push_back(uint8_t(v >> (8 * i)));
}

constexpr uint32_t kJson = 0x4E4F534A, kBin = 0x004E4942;

struct Chunk {
    uint32_t type;
    std::vector<uint8_t> data;
    bool pad = true; // pad to a multiple of 4 (JSON with spaces, others with zeros)
};

// A GLB of the given chunks; the header's length is the sum unless `declared` says otherwise.
std::vector<uint8_t> glb(const std::vector<Chunk>& chunks, int64_t declared = -1) {
    std::vector<uint8_t> body;
    for (Chunk c : chunks) {
        while (c.pad && c.data.size() % 4)
            c.data.push_back(c.type == kJson ? ' ' : 0);
        put32(body, uint32_t(c.data.size()));
        put32(body, c.type);
        body.insert(body.end(), c.data.begin(), c.data.end());
    }
    std::vector<uint8_t> out;
    put32(out, 0x46546C67);
    put32(out, 2);
    put32(out, declared >= 0 ? uint32_t(declared) : uint32_t(12 + body.size()));
    out.insert(out.end(), body.begin(), body.end());
    return out;
}

Chunk jsonChunk(const json& doc) {
    const std::string text = doc.dump();
    return {kJson, {text.begin(), text.end()}};
}

// triangle.gltf as GLB parts: its JSON without the buffer's uri, and triangle.bin.
json triangleJson() {
    json doc = json::parse(readText(kData / "triangle.gltf"));
    doc["buffers"][0].erase("uri");
    return doc;
}
Chunk triangleBin() {
    const std::string bin = readText(kData / "triangle.bin");
    return {kBin, {bin.begin(), bin.end()}};
}

struct Loaded {
    std::optional<Scene> scene;
    LoadReport report;
};
Loaded loadBytes(const std::vector<uint8_t>& bytes, const std::string& name) {
    Loaded l;
    l.scene = loadGltfFromMemory(bytes, kData, name, l.report);
    return l;
}
Loaded loadJson(const json& doc) {
    const std::string text = doc.dump();
    return loadBytes({text.begin(), text.end()}, "variant.gltf");
}
} // namespace

TEST_CASE("accessors without a bufferView are zeros, sparse ones zeros plus their values") {
    LoadReport report;
    auto scene = loadGltf(kData / "accessor_without_view.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    const Primitive& sparse = scene->meshes[0].primitives[0];
    REQUIRE(sparse.positions.size() == 3);
    CHECK(sparse.positions[0] == glm::vec3(0, 0, 0));
    CHECK(sparse.positions[1] == glm::vec3(1, 0, 0));
    CHECK(sparse.positions[2] == glm::vec3(0, 1, 0));
    CHECK(sparse.texcoords[0] == std::vector<glm::vec2>(3, glm::vec2(0.0f)));
    // Indices without a bufferView: 0 0 0, one degenerate triangle (flat normals expand it).
    const Primitive& zeros = scene->meshes[1].primitives[0];
    CHECK(zeros.triangleCount() == 1);
    CHECK(zeros.positions == std::vector<glm::vec3>(3, glm::vec3(0.0f)));
}

TEST_CASE("data URIs: percent-encoded and any media type decode") {
    // accessor_without_view.gltf's buffer is percent-encoded; this file's images are a
    // percent-encoded PNG and a base64 one with a media type tinygltf does not know.
    LoadReport report;
    auto scene = loadGltf(kData / "image_data_uri.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(report.warnings.empty());
    REQUIRE(scene->images.size() == 2);
    for (const Image& image : scene->images) {
        CHECK(image.source == "data URI");
        REQUIRE(image.width == 2);
        REQUIRE(image.height == 2);
        CHECK(image.pixels[0] == 10);
        CHECK(image.pixels[1] == 200);
        CHECK(image.pixels[2] == 30);
    }
}

TEST_CASE("a UTF-8 byte-order mark: ignored with a warning in .gltf, an error in GLB") {
    LoadReport report;
    auto scene = loadGltf(kData / "bom.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] == "bom.gltf: the JSON starts with a UTF-8 byte-order mark, which "
                                "glTF forbids; it is ignored");
    Chunk withBom = jsonChunk(triangleJson());
    withBom.data.insert(withBom.data.begin(), {0xEF, 0xBB, 0xBF});
    const Loaded l = loadBytes(glb({withBom, triangleBin()}), "bom.glb");
    CHECK_FALSE(l.scene);
    CHECK(l.report.error ==
          "bom.glb: GLB JSON chunk starts with a UTF-8 byte-order mark (glTF forbids it)");
}

TEST_CASE("GLB: buffers without a uri load, and reading one that has no data is an error") {
    json doc = triangleJson();
    doc["buffers"].push_back({{"byteLength", 16}}); // no uri, not the BIN chunk
    doc["bufferViews"].push_back({{"buffer", 1}, {"byteLength", 16}});
    const Loaded unused = loadBytes(glb({jsonChunk(doc), triangleBin()}), "extra.glb");
    REQUIRE_MESSAGE(unused.scene, unused.report.error);
    CHECK(unused.scene->triangleCount() == 1);

    doc["accessors"][0]["bufferView"] = 4;
    doc["accessors"][0]["count"] = 1;
    const Loaded used = loadBytes(glb({jsonChunk(doc), triangleBin()}), "extra.glb");
    CHECK_FALSE(used.scene);
    CHECK(used.report.error == "extra.glb: mesh 0 primitive 0 POSITION: accessor 0: bufferView "
                               "4: buffer 1 has no data (no uri, and it is not the GLB BIN "
                               "chunk)");
}

TEST_CASE("GLB: trailing bytes and unknown chunks are warnings, chunk errors are refused") {
    const Chunk js = jsonChunk(triangleJson());
    const Chunk bin = triangleBin();
    const std::vector<uint8_t> good = glb({js, bin});

    std::vector<uint8_t> trailing = good;
    trailing.insert(trailing.end(), {1, 2, 3, 4, 5});
    const Loaded t = loadBytes(trailing, "t.glb");
    REQUIRE_MESSAGE(t.scene, t.report.error);
    CHECK(t.report.warnings ==
          std::vector<std::string>{"t.glb: GLB has 5 bytes after its declared length " +
                                   std::to_string(good.size()) + "; they are ignored"});

    const Loaded u = loadBytes(glb({js, bin, {0x54534554, {1, 2, 3, 4}}}), "u.glb");
    REQUIRE_MESSAGE(u.scene, u.report.error);
    CHECK(u.report.warnings ==
          std::vector<std::string>{"u.glb: GLB chunk 2 (0x54534554): unknown chunk type, ignored"});

    Chunk unaligned = bin;
    unaligned.data.resize(bin.data.size() - 2);
    unaligned.pad = false;
    Chunk shortJson = js;
    shortJson.pad = false;
    shortJson.data.push_back(' ');
    struct Case {
        std::vector<uint8_t> file;
        std::string message;
    };
    const Case cases[] = {
        {glb({js, js, bin}), "GLB chunk 1 (JSON): a second JSON chunk"},
        {glb({js, bin, bin}), "GLB chunk 2 (BIN): a second BIN chunk"},
        {glb({bin, js}), "GLB first chunk is BIN, not JSON"},
        {glb({js, {0x54534554, {1, 2, 3, 4}}, bin}),
         "GLB chunk 2 (BIN): the BIN chunk must be the second chunk"},
        {glb({js, unaligned}), "GLB chunk 1 (BIN): length 90 is not a multiple of 4"},
        {glb({shortJson, bin}), "GLB chunk 0 (JSON): length " +
                                    std::to_string(shortJson.data.size()) +
                                    " is not a multiple of 4"},
        {glb({{kJson, {}}, bin}), "GLB chunk 0 (JSON): the JSON chunk is empty"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.message);
        const Loaded l = loadBytes(c.file, "c.glb");
        CHECK_FALSE(l.scene);
        CHECK(l.report.error == "c.glb: " + c.message);
    }
    // A chunk whose length runs past the end: BIN's length patched to 4 bytes more.
    std::vector<uint8_t> past = good;
    const size_t binHeader = 12 + 8 + js.data.size() + (4 - js.data.size() % 4) % 4;
    past[binHeader] = uint8_t(past[binHeader] + 4);
    const Loaded p = loadBytes(past, "p.glb");
    CHECK(p.report.error == "p.glb: GLB chunk 1 (BIN): length 96 runs past the end of the file");
}

TEST_CASE("bad files from the validator's error list give their exact message") {
    struct Case {
        const char* file;
        const char* message;
    };
    const Case cases[] = {
        {"bad_data_uri.gltf", "buffer 0: data URI: a data URI needs the form data:[<media "
                              "type>][;base64],<data>"},
        {"position_outside_bounds.gltf",
         "mesh 0 primitive 0 POSITION: accessor 0: element 1 (1, 0, 0) is outside the "
         "declared min [0, 0, 0] / max [0.5, 1, 0]"},
        {"normalized_outside_bounds.gltf", // min/max bound the stored integers, exactly
         "mesh 0 primitive 0 POSITION: accessor 0: element 2 (0, 16385, 0) is outside the "
         "declared min [0, 0, 0] / max [16384, 16384, 0]"},
        {"stride_not_multiple_of_4.gltf", "bufferView 0: byteStride 14 is not a multiple of 4"},
        {"stride_too_large.gltf", "bufferView 0: byteStride 256 is outside 4..252"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.file);
        LoadReport report;
        const fs::path path = kData / "bad" / c.file;
        REQUIRE(fs::exists(path));
        CHECK_FALSE(loadGltf(path, report));
        CHECK(report.error == path.string() + ": " + c.message);
    }
}

TEST_CASE("every index must resolve: one message for each kind of reference") {
    const json base = json::parse(readText(kData / "references.gltf"));
    {
        const Loaded ok = loadJson(base);
        REQUIRE_MESSAGE(ok.scene, ok.report.error);
    }
    struct Case {
        const char* pointer; // a JSON pointer into references.gltf
        json value;
        const char* message;
    };
    const Case cases[] = {
        {"/scene", 1, "the default scene: scene 1 does not exist (1 scenes)"},
        {"/scenes/0/nodes/0", 5, "scene 0: node 5 does not exist (2 nodes)"},
        {"/nodes/0/mesh", 1, "node 0: mesh 1 does not exist (1 meshes)"},
        {"/nodes/0/skin", 0, "node 0: skin 0 does not exist (0 skins)"},
        {"/nodes/0/camera", 2, "node 0: camera 2 does not exist (1 cameras)"},
        {"/nodes/0/children/0", 2, "node 0: child 2 does not exist (2 nodes)"},
        {"/nodes/0/children/0", -1, "node 0: child -1 is negative"},
        {"/meshes/0/primitives/0/attributes/POSITION", 9,
         "mesh 0 primitive 0 POSITION: accessor 9 does not exist (4 accessors)"},
        {"/meshes/0/primitives/0/indices", 4,
         "mesh 0 primitive 0 indices: accessor 4 does not exist (4 accessors)"},
        {"/meshes/0/primitives/0/material", 1,
         "mesh 0 primitive 0: material 1 does not exist (1 materials)"},
        {"/meshes/0/primitives/0/targets", json::array({{{"POSITION", 7}}}),
         "mesh 0 primitive 0 target 0 POSITION: accessor 7 does not exist (4 accessors)"},
        {"/materials/0/pbrMetallicRoughness/baseColorTexture/index", 3,
         "material 0 baseColorTexture: texture 3 does not exist (1 textures)"},
        {"/materials/0/normalTexture/index", 1,
         "material 0 normalTexture: texture 1 does not exist (1 textures)"},
        {"/textures/0/sampler", 1, "texture 0: sampler 1 does not exist (1 samplers)"},
        {"/textures/0/source", 1, "texture 0: source image 1 does not exist (1 images)"},
        {"/images/0/bufferView", 5, "image 0: bufferView 5 does not exist"},
        {"/accessors/1/bufferView", 5, "accessor 1: bufferView 5 does not exist (5 bufferViews)"},
        {"/animations/0/channels/0/sampler", 1,
         "animation 0 channel 0: sampler 1 does not exist (1 samplers)"},
        {"/animations/0/channels/0/target/node", 2,
         "animation 0 channel 0: target node 2 does not exist (2 nodes)"},
        {"/animations/0/samplers/0/input", 4,
         "animation 0 sampler 0 input: accessor 4 does not exist (4 accessors)"},
        {"/animations/0/samplers/0/output", 4,
         "animation 0 sampler 0 output: accessor 4 does not exist (4 accessors)"},
        {"/bufferViews/0/buffer", 1, "bufferView 0: buffer 1 does not exist"},
    };
    for (const Case& c : cases) {
        CAPTURE(c.pointer);
        json doc = base;
        doc[json::json_pointer(c.pointer)] = c.value;
        const Loaded l = loadJson(doc);
        CHECK_FALSE(l.scene);
        CHECK(l.report.error == std::string("variant.gltf: ") + c.message);
    }
}

namespace {
// tests/data/valid/<name>, loaded; REQUIREs that it loads.
Loaded loadValid(const std::string& name) {
    Loaded l;
    l.scene = loadGltf(kData / "valid" / name, l.report);
    REQUIRE_MESSAGE(l.scene, l.report.error);
    return l;
}
json validJson(const std::string& name) {
    return json::parse(readText(kData / "valid" / name));
}
} // namespace

TEST_CASE("integers written with a fraction or an exponent load like integers") {
    // "count": 3.0, "componentType": 5.123e3, "byteOffset": 3.6e1, ...: JSON has one number
    // type, and the validator takes an integral value wherever glTF wants an integer.
    const Loaded l = loadValid("integral_floats.gltf");
    CHECK(l.report.warnings.empty());
    const Primitive& p = l.scene->meshes[0].primitives[0];
    CHECK(p.positions == std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    CHECK(p.indices == std::vector<uint32_t>{0, 1, 2});
    CHECK(l.scene->node(NodeId{0u}).mesh == MeshId{0u});

    json doc = validJson("integral_floats.gltf"); // a fraction is still not an integer
    doc["buffers"][0]["byteLength"] = 44.5;
    CHECK(loadJson(doc).report.error == "variant.gltf: buffer 0: byteLength is not an integer");
    doc = validJson("integral_floats.gltf");
    doc["meshes"][0]["primitives"][0]["indices"] = 1.5;
    CHECK(loadJson(doc).report.error ==
          "variant.gltf: mesh 0 primitive 0 indices: accessor index 1.5 is not an integer");
}

TEST_CASE("a light of a type KHR_lights_punctual does not define is ignored with a warning") {
    const Loaded l = loadValid("light_unknown_type.gltf");
    REQUIRE(l.report.warnings.size() == 1);
    CHECK(l.report.warnings[0] ==
          "light_unknown_type.gltf: light 1: unknown type 'area' (KHR_lights_punctual defines "
          "directional, point and spot); the light is ignored");
    const Scene& scene = *l.scene;
    REQUIRE(scene.lights.size() == 2); // bulb and torch; the panel is gone
    CHECK(scene.lights[0].name == "bulb");
    CHECK(scene.lights[0].type == LightType::Point);
    CHECK(scene.lights[0].intensity == 2.0f);
    CHECK(scene.lights[1].name == "torch");
    CHECK(scene.lights[1].type == LightType::Spot);
    CHECK(scene.lights[1].outerConeAngle == 0.5f);
    CHECK(scene.node(NodeId{1u}).light == LightId{0u});
    CHECK_FALSE(scene.node(NodeId{2u}).light.valid()); // the panel's node carries nothing
    CHECK(scene.node(NodeId{3u}).light == LightId{1u});
}

TEST_CASE("a perspective yfov of pi or more is clamped to 179 degrees with a warning") {
    const Loaded l = loadValid("camera_yfov_pi.gltf");
    REQUIRE(l.report.warnings.size() == 1); // the validator's CAMERA_YFOV_GEQUAL_PI
    CHECK(l.report.warnings[0] == "camera_yfov_pi.gltf: camera 0: yfov 3.5 is not less than pi; "
                                  "clamped to 179 degrees (3.12414)");
    REQUIRE(l.scene->cameras.size() == 3);
    CHECK(l.scene->cameras[0].yfov == doctest::Approx(179.0 / 180.0 * 3.14159265358979));
    CHECK(l.scene->cameras[1].yfov == 3.14159265358979); // just under pi: kept
    CHECK(l.scene->cameras[2].yfov == 3.1);
    const glm::dmat4 projection = l.scene->cameras[0].projection(1.0);
    CHECK(projection[1][1] ==
          doctest::Approx(1.0 / std::tan(0.5 * 179.0 / 180.0 * 3.14159265358979)));

    json doc = validJson("camera_yfov_pi.gltf"); // the schema's exclusiveMinimum 0: an error
    doc["cameras"][0]["perspective"]["yfov"] = 0;
    CHECK(loadJson(doc).report.error ==
          "variant.gltf: camera 0: yfov 0.000000 is not a positive number");
}

TEST_CASE(
    "unused accessors of an unknown type or componentType are warnings and reading one fails") {
    const Loaded l = loadValid("accessor_unknown_type.gltf");
    REQUIRE(l.report.warnings.size() == 2); // the validator's two VALUE_NOT_IN_LIST warnings
    CHECK(l.report.warnings[0] == "accessor_unknown_type.gltf: accessor 1: unknown type 'VEC5' "
                                  "(ignored while nothing reads the accessor)");
    CHECK(l.report.warnings[1] == "accessor_unknown_type.gltf: accessor 2: unknown componentType "
                                  "5130 (ignored while nothing reads the accessor)");
    CHECK(l.scene->triangleCount() == 1);

    json doc = validJson("accessor_unknown_type.gltf");
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 1;
    CHECK(loadJson(doc).report.error ==
          "variant.gltf: mesh 0 primitive 0 POSITION: accessor 1: unknown type 'VEC5'");
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 2;
    CHECK(loadJson(doc).report.error ==
          "variant.gltf: mesh 0 primitive 0 POSITION: accessor 2: componentType 5130 is not a "
          "glTF 2.0 type");
}

TEST_CASE("normalized positions: min/max bound the stored integers and the box is converted") {
    // glTF 2.0, 3.6.2.5: min/max are the stored values; `normalized` does not apply to them.
    const Loaded l = loadValid("normalized_bounds.gltf");
    CHECK(l.report.warnings.empty());
    const Primitive& shorts = l.scene->meshes[0].primitives[0];
    // Element 1 on min x (-32767 -> -1), element 2 on max x (32767 -> 1), element 3 on max y.
    CHECK(shorts.positions == std::vector<glm::vec3>{{0, 0, 0},
                                                     {-1, 16384 / 32767.0f, 0},
                                                     {1, -16384 / 32767.0f, 100 / 32767.0f},
                                                     {0, 1, -100 / 32767.0f}});
    CHECK(shorts.bounds.min ==
          glm::dvec3(-1.0, double(-16384 / 32767.0f), double(-100 / 32767.0f)));
    CHECK(shorts.bounds.max == glm::dvec3(1.0, 1.0, double(100 / 32767.0f)));
    // Unsigned bytes; element 3 is a sparse substitution lying on max y and z.
    const Primitive& bytes = l.scene->meshes[0].primitives[1];
    CHECK(bytes.positions == std::vector<glm::vec3>{{0, 0, 0},
                                                    {1, 0, 0},
                                                    {0, 128 / 255.0f, 0},
                                                    {51 / 255.0f, 200 / 255.0f, 64 / 255.0f}});
    CHECK(bytes.bounds.min == glm::dvec3(0.0));
    CHECK(bytes.bounds.max == glm::dvec3(1.0, double(200 / 255.0f), double(64 / 255.0f)));

    json doc = validJson("normalized_bounds.gltf"); // the sparse value one past max z
    doc["accessors"][2]["max"][2] = 63;
    CHECK(loadJson(doc).report.error ==
          "variant.gltf: mesh 0 primitive 1 POSITION: accessor 2: element 3 (51, 200, 64) is "
          "outside the declared min [0, 0, 0] / max [255, 200, 63]");
}

TEST_CASE("sparse accessors in morph targets, animation samplers and instancing") {
    const Loaded l = loadValid("sparse_everywhere.gltf");
    CHECK(l.report.warnings.empty());
    const Scene& scene = *l.scene;
    const Primitive& p = scene.meshes[0].primitives[0];
    REQUIRE(p.targets.size() == 2);
    // Target 0 has no bufferView (sparse on zeros), target 1 a bufferView of zeros.
    CHECK(p.targets[0].positions ==
          std::vector<glm::vec3>{{0, 0, 0}, {0, 0, 0}, {0, 0, 0.5f}, {0, 0, 0}});
    CHECK(p.targets[1].positions ==
          std::vector<glm::vec3>{{0.25f, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, -0.25f, 0}});
    REQUIRE(scene.animations.size() == 1);
    const AnimationSampler& sampler = scene.animations[0].samplers[0];
    CHECK(sampler.times == std::vector<float>{0, 1, 2});
    CHECK(sampler.values == std::vector<float>{0, 0, 1, 0.5f, 0, 1});
    const std::vector<glm::dmat4>& instances = scene.node(NodeId{1u}).instances;
    REQUIRE(instances.size() == 3);
    CHECK(glm::dvec3(instances[0][3]) == glm::dvec3(2, 0, 0));
    CHECK(glm::dvec3(instances[1][3]) == glm::dvec3(0, 3, 0));
    CHECK(glm::dvec3(instances[2][3]) == glm::dvec3(2, 0, 0));
}
