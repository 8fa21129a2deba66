// scenegraph/GltfConstants.h writes glTF's numbers out by hand: each is checked against
// tinygltf's definitions (an independent copy of the spec's table), and the loader's mapping of
// samplers and primitive modes is checked on a file that uses every value.

#include "scenegraph/GltfConstants.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <filesystem>
#include <fstream>

using namespace penumbra;
using gltf::ComponentType, gltf::Mode, gltf::SamplerFilter, gltf::SamplerWrap, gltf::BufferTarget;

static_assert(int(ComponentType::Byte) == TINYGLTF_COMPONENT_TYPE_BYTE);
static_assert(int(ComponentType::UnsignedByte) == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);
static_assert(int(ComponentType::Short) == TINYGLTF_COMPONENT_TYPE_SHORT);
static_assert(int(ComponentType::UnsignedShort) == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
static_assert(int(ComponentType::UnsignedInt) == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
static_assert(int(ComponentType::Float) == TINYGLTF_COMPONENT_TYPE_FLOAT);
static_assert(int(Mode::Points) == TINYGLTF_MODE_POINTS);
static_assert(int(Mode::Lines) == TINYGLTF_MODE_LINE);
static_assert(int(Mode::LineLoop) == TINYGLTF_MODE_LINE_LOOP);
static_assert(int(Mode::LineStrip) == TINYGLTF_MODE_LINE_STRIP);
static_assert(int(Mode::Triangles) == TINYGLTF_MODE_TRIANGLES);
static_assert(int(Mode::TriangleStrip) == TINYGLTF_MODE_TRIANGLE_STRIP);
static_assert(int(Mode::TriangleFan) == TINYGLTF_MODE_TRIANGLE_FAN);
static_assert(int(SamplerFilter::Nearest) == TINYGLTF_TEXTURE_FILTER_NEAREST);
static_assert(int(SamplerFilter::Linear) == TINYGLTF_TEXTURE_FILTER_LINEAR);
static_assert(int(SamplerFilter::NearestMipmapNearest) ==
              TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST);
static_assert(int(SamplerFilter::LinearMipmapNearest) ==
              TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST);
static_assert(int(SamplerFilter::NearestMipmapLinear) ==
              TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR);
static_assert(int(SamplerFilter::LinearMipmapLinear) ==
              TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR);
static_assert(int(SamplerWrap::Repeat) == TINYGLTF_TEXTURE_WRAP_REPEAT);
static_assert(int(SamplerWrap::ClampToEdge) == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE);
static_assert(int(SamplerWrap::MirroredRepeat) == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT);
static_assert(int(BufferTarget::ArrayBuffer) == TINYGLTF_TARGET_ARRAY_BUFFER);
static_assert(int(BufferTarget::ElementArrayBuffer) == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

TEST_CASE("isIndexType accepts exactly the unsigned byte, short and int component types") {
    CHECK(gltf::isIndexType(ComponentType::UnsignedByte));
    CHECK(gltf::isIndexType(ComponentType::UnsignedShort));
    CHECK(gltf::isIndexType(ComponentType::UnsignedInt));
    CHECK_FALSE(gltf::isIndexType(ComponentType::Byte));
    CHECK_FALSE(gltf::isIndexType(ComponentType::Short));
    CHECK_FALSE(gltf::isIndexType(ComponentType::Float));
    CHECK_FALSE(gltf::isIndexType(ComponentType(5124))); // signed int: not a glTF 2.0 type
}

namespace {
nlohmann::json triangleJson() {
    std::ifstream in(std::filesystem::path(PENUMBRA_TEST_DATA_DIR) / "triangle.gltf");
    return nlohmann::json::parse(in);
}

std::optional<Scene> loadJson(const nlohmann::json& doc, LoadReport& report) {
    const std::string text = doc.dump();
    return loadGltfFromMemory({reinterpret_cast<const uint8_t*>(text.data()), text.size()},
                              PENUMBRA_TEST_DATA_DIR, "constants.gltf", report);
}
} // namespace

TEST_CASE("every glTF sampler filter and wrap number maps to its Sampler value") {
    nlohmann::json doc = triangleJson();
    struct Case {
        int mag, min, wrapS, wrapT;
        Sampler expected;
    };
    const Case cases[] = {
        {9728,
         9728,
         33071,
         33648,
         {Filter::Nearest, Filter::Nearest, MipFilter::None, Wrap::ClampToEdge,
          Wrap::MirroredRepeat}},
        {9729,
         9729,
         10497,
         33071,
         {Filter::Linear, Filter::Linear, MipFilter::None, Wrap::Repeat, Wrap::ClampToEdge}},
        {9728,
         9984,
         33648,
         10497,
         {Filter::Nearest, Filter::Nearest, MipFilter::Nearest, Wrap::MirroredRepeat,
          Wrap::Repeat}},
        {9729,
         9985,
         10497,
         10497,
         {Filter::Linear, Filter::Linear, MipFilter::Nearest, Wrap::Repeat, Wrap::Repeat}},
        {9729,
         9986,
         10497,
         10497,
         {Filter::Linear, Filter::Nearest, MipFilter::Linear, Wrap::Repeat, Wrap::Repeat}},
        {9728,
         9987,
         10497,
         10497,
         {Filter::Nearest, Filter::Linear, MipFilter::Linear, Wrap::Repeat, Wrap::Repeat}},
    };
    for (const Case& c : cases) {
        doc["samplers"].push_back(
            {{"magFilter", c.mag}, {"minFilter", c.min}, {"wrapS", c.wrapS}, {"wrapT", c.wrapT}});
        doc["textures"].push_back({{"sampler", doc["samplers"].size() - 1}});
    }
    doc["samplers"].push_back(nlohmann::json::object()); // all unset: linear, trilinear, repeat
    doc["textures"].push_back({{"sampler", doc["samplers"].size() - 1}});

    LoadReport report;
    const auto scene = loadJson(doc, report);
    REQUIRE_MESSAGE(scene, report.error);
    REQUIRE(scene->textures.size() == std::size(cases) + 1);
    for (size_t i = 0; i <= std::size(cases); ++i) {
        CAPTURE(i);
        const Sampler expected = i < std::size(cases) ? cases[i].expected : Sampler{};
        const Sampler& got = scene->textures[i].sampler;
        CHECK(got.magFilter == expected.magFilter);
        CHECK(got.minFilter == expected.minFilter);
        CHECK(got.mipFilter == expected.mipFilter);
        CHECK(got.wrapS == expected.wrapS);
        CHECK(got.wrapT == expected.wrapT);
    }
}

TEST_CASE("every glTF primitive mode number maps to its PrimitiveMode") {
    // The triangle's three indices 0 1 2 drawn in each mode; strips, loops and fans become lists
    // (the elements worked out by hand from glTF 2.0, 3.7.2.1), LINES drops its odd last index.
    struct Case {
        int mode;
        PrimitiveMode expected;
        std::vector<uint32_t> indices; // before flat normals unshare the triangles' vertices
        size_t warnings;
    };
    const Case cases[] = {
        {0, PrimitiveMode::Points, {0, 1, 2}, 0},
        {1, PrimitiveMode::Lines, {0, 1}, 1},
        {2, PrimitiveMode::Lines, {0, 1, 1, 2, 2, 0}, 0},
        {3, PrimitiveMode::Lines, {0, 1, 1, 2}, 0},
        {4, PrimitiveMode::Triangles, {}, 0},
        {5, PrimitiveMode::Triangles, {}, 0},
        {6, PrimitiveMode::Triangles, {}, 0},
    };
    for (const Case& c : cases) {
        CAPTURE(c.mode);
        nlohmann::json doc = triangleJson();
        doc["meshes"][0]["primitives"][0]["mode"] = c.mode;
        doc.erase("animations");
        LoadReport report;
        const auto scene = loadJson(doc, report);
        REQUIRE_MESSAGE(scene, report.error);
        const Primitive& p = scene->meshes[0].primitives[0];
        CHECK(p.mode == c.expected);
        CHECK(report.warnings.size() == c.warnings);
        if (c.expected == PrimitiveMode::Triangles) {
            // No NORMAL: flat normals unshare the one triangle's corners, in the fan's and the
            // strip's order 1 2 0 and 0 1 2: the same triangle, the same (front-facing) normal.
            CHECK(p.elementCount() == 3);
            CHECK(p.normalsGenerated);
            CHECK(p.normals[0] == glm::vec3(0.0f, 0.0f, 1.0f));
        } else {
            CHECK(p.indices == c.indices);
        }
        CHECK(scene->triangleCount() == (c.mode >= 4 ? 1u : 0u));
    }
}
