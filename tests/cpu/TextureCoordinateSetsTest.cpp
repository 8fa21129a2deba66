// Texture coordinate sets beyond TEXCOORD_1: a material's textures may use any two sets, which
// the loader puts into the primitive's two slots (Material::texcoordSets). glTF Transform's
// palette adds TEXCOORD_2 to meshes that already have two sets (tests/data/quantized/README.md).

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

// A triangle with TEXCOORD_0..2 (u = 0.1, 0.2, 0.3 for the three sets, v = 0), its
// material's textures given as JSON members; the textures have no image (valid glTF).
std::optional<Scene> loadTriangle(const std::string& textures, LoadReport& report) {
    // 3 positions (36 bytes), then 3 x 3 texture coordinates (72 bytes), all floats.
    std::string bytes;
    auto put = [&](float v) { bytes.append(reinterpret_cast<const char*>(&v), 4); };
    for (float v : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
        put(v);
    for (int set = 0; set < 3; ++set)
        for (int corner = 0; corner < 3; ++corner)
            put(0.1f * float(set + 1)), put(0.0f);
    static const char* kAlphabet =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string base64;
    for (size_t i = 0; i < bytes.size(); i += 3) {
        const uint32_t n = uint32_t(uint8_t(bytes[i])) << 16 |
                           uint32_t(uint8_t(bytes[i + 1])) << 8 | uint8_t(bytes[i + 2]);
        for (int k = 3; k >= 0; --k)
            base64 += kAlphabet[(n >> (6 * k)) & 63];
    }
    const std::string json = R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1,
            "TEXCOORD_1": 2, "TEXCOORD_2": 3}, "material": 0}]}],
        "samplers": [{}], "textures": [{"sampler": 0}],
        "materials": [{)" + textures +
                             R"(}],
        "buffers": [{"byteLength": 108, "uri": "data:application/octet-stream;base64,)" +
                             base64 + R"("}],
        "bufferViews": [{"buffer": 0, "byteLength": 108}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 0, "byteOffset": 36, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 0, "byteOffset": 60, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 0, "byteOffset": 84, "componentType": 5126, "count": 3, "type": "VEC2"}
        ]})";
    const std::span<const uint8_t> data(reinterpret_cast<const uint8_t*>(json.data()), json.size());
    return loadGltfFromMemory(data, ".", "sets.gltf", report);
}

// The warnings about texture coordinates (the image-less texture has its own warning).
std::vector<std::string> texcoordWarnings(const LoadReport& report) {
    std::vector<std::string> out;
    for (const std::string& warning : report.warnings)
        if (warning.find("TEXCOORD") != std::string::npos)
            out.push_back(warning);
    return out;
}

// The u of the slot's first corner: 0.1 (n + 1) for TEXCOORD_n.
float slotU(const Scene& scene, size_t slot) {
    const auto& uvs = scene.meshes.at(0).primitives.at(0).texcoords[slot];
    REQUIRE(uvs.size() == 3);
    return uvs[0].x;
}

} // namespace

TEST_CASE("texture coordinate sets: TEXCOORD_2 takes the slot the material leaves free") {
    LoadReport report;
    auto scene = loadTriangle(R"("pbrMetallicRoughness": {"baseColorTexture":
        {"index": 0, "texCoord": 2}}, "normalTexture": {"index": 0})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    CHECK(texcoordWarnings(report).empty());
    const Material& m = scene->materials.at(0);
    CHECK(m.texcoordSets == std::array<uint32_t, 2>{0, 2});
    CHECK(m.baseColorTexture.texCoord == 1);
    CHECK(m.normalTexture.texCoord == 0);
    CHECK(slotU(*scene, 0) == doctest::Approx(0.1f));
    CHECK(slotU(*scene, 1) == doctest::Approx(0.3f)); // TEXCOORD_2 in slot 1
}

TEST_CASE("texture coordinate sets: with slot 1 used, TEXCOORD_2 goes to slot 0, and "
          "KHR_texture_transform's texCoord counts") {
    LoadReport report;
    auto scene = loadTriangle(R"("pbrMetallicRoughness": {"baseColorTexture": {"index": 0,
        "texCoord": 1}}, "emissiveTexture": {"index": 0, "texCoord": 0,
        "extensions": {"KHR_texture_transform": {"texCoord": 2}}})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    CHECK(texcoordWarnings(report).empty());
    const Material& m = scene->materials.at(0);
    CHECK(m.texcoordSets == std::array<uint32_t, 2>{2, 1});
    CHECK(m.baseColorTexture.texCoord == 1);
    CHECK(m.emissiveTexture.texCoord == 0);
    CHECK(slotU(*scene, 0) == doctest::Approx(0.3f));
    CHECK(slotU(*scene, 1) == doctest::Approx(0.2f));
}

TEST_CASE("texture coordinate sets: a third set in one material is a warning and draws "
          "slot 0") {
    LoadReport report;
    auto scene = loadTriangle(R"("pbrMetallicRoughness": {"baseColorTexture": {"index": 0},
        "metallicRoughnessTexture": {"index": 0, "texCoord": 1}},
        "occlusionTexture": {"index": 0, "texCoord": 2})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    const Material& m = scene->materials.at(0);
    CHECK(m.texcoordSets == std::array<uint32_t, 2>{0, 1});
    CHECK(m.occlusionTexture.texCoord == 0);
    const std::vector<std::string> warnings = texcoordWarnings(report);
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0] ==
          "sets.gltf: material 0 occlusionTexture: TEXCOORD_2 is a third texture coordinate set "
          "in the material (two are drawn); using TEXCOORD_0");
}

TEST_CASE("texture coordinate sets: glTF Transform's palette colours come through TEXCOORD_2") {
    // two-sets-palette.glb: palette merged the three plain-colour materials into one whose
    // baseColorTexture (a palette, nearest-filtered) uses TEXCOORD_2. The texel at each
    // primitive's palette coordinates is that primitive's source colour.
    const fs::path folder = fs::path(PENUMBRA_TEST_DATA_DIR) / "quantized";
    LoadReport sourceReport, report;
    const auto source = loadGltf(folder / "two-sets.gltf", sourceReport);
    const auto palette = loadGltf(folder / "two-sets-palette.glb", report);
    REQUIRE_MESSAGE(source, sourceReport.error);
    REQUIRE_MESSAGE(palette, report.error);
    CHECK(report.warnings.empty());
    REQUIRE(palette->materials.size() == 1);
    const Material& m = palette->materials[0];
    CHECK(m.texcoordSets == std::array<uint32_t, 2>{0, 2});
    REQUIRE(m.baseColorTexture.texCoord == 1);
    const Image& image =
        palette->images.at(palette->textures.at(m.baseColorTexture.texture.index()).image.index());
    REQUIRE(image.decoded());
    REQUIRE(palette->meshes.size() == source->meshes.size());
    for (size_t i = 0; i < source->meshes.size(); ++i) {
        INFO("mesh " << i);
        const Primitive& p = palette->meshes[i].primitives.at(0);
        const glm::vec4 factor =
            source->materials.at(source->meshes[i].primitives.at(0).material.index())
                .baseColorFactor;
        REQUIRE(p.texcoords[1].size() == p.positions.size());
        const glm::vec2 uv = p.texcoords[1][0];
        const int x = std::clamp(int(uv.x * float(image.width)), 0, image.width - 1);
        const int y = std::clamp(int(uv.y * float(image.height)), 0, image.height - 1);
        for (int c = 0; c < 3; ++c) {
            // The palette stores the linear factor sRGB-encoded in 8 bits.
            const double linear = factor[c];
            const double srgb =
                linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
            CHECK(std::abs(int(image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * 4 +
                                            size_t(c)]) -
                           int(std::lround(srgb * 255.0))) <= 1);
        }
    }
}
