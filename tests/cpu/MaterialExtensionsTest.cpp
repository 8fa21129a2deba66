// The material extensions the loader reads into Material (KHR_materials_ior, _specular,
// _transmission), their limits and their warnings.

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <string>

using namespace penumbra;

namespace {

// One material with the given extensions; `textures` is the file's texture array (samplers
// only, no image: a texture without a source is valid glTF and needs no file).
std::optional<Scene> loadMaterial(const std::string& extensions, LoadReport& report,
                                  const std::string& textures = "[]") {
    const std::string json = R"({"asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_materials_ior", "KHR_materials_specular",
                           "KHR_materials_transmission", "KHR_texture_transform"],
        "samplers": [{}], "textures": )" +
                             textures + R"(,
        "materials": [{"extensions": {)" +
                             extensions + R"(}}]})";
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(json.data()),
                                         json.size());
    return loadGltfFromMemory(bytes, ".", "material.gltf", report);
}

} // namespace

TEST_CASE("material extensions: ior, specular and transmission factors") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_ior": {"ior": 1.8},
        "KHR_materials_specular": {"specularFactor": 0.5, "specularColorFactor": [1, 0.5, -2]},
        "KHR_materials_transmission": {"transmissionFactor": 0.25})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    const Material& m = scene->materials.at(0);
    CHECK(m.ior == doctest::Approx(1.8));
    CHECK(m.specularFactor == doctest::Approx(0.5));
    CHECK(m.specularColorFactor == glm::vec3(1.0f, 0.5f, 0.0f)); // negative clamps to 0
    CHECK(m.transmission == doctest::Approx(0.25));
    CHECK(report.warnings.empty()); // transmission is drawn see-through (docs/materials.md)
}

TEST_CASE("material extensions: an ior below 1 is a warning") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_ior": {"ior": 0.5})", report);
    INFO(report.error);
    REQUIRE(scene);
    CHECK(scene->materials.at(0).ior == doctest::Approx(1.5));
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] ==
          "material.gltf: material 0: KHR_materials_ior ior 0.500000 is not 0 or >= 1; using 1.5");
}

TEST_CASE("material extensions: KHR_materials_specular's textures are read with their slots") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_specular": {"specularTexture": {"index": 1},
        "specularColorTexture": {"index": 0, "texCoord": 1, "extensions":
            {"KHR_texture_transform": {"offset": [0.5, 0.25], "rotation": 0.5}}}})",
                              report, R"([{"sampler": 0}, {"sampler": 0}])");
    INFO(report.error);
    REQUIRE(scene);
    const Material& m = scene->materials.at(0);
    for (const std::string& warning : report.warnings)
        CHECK(warning.find("specular") == std::string::npos);
    REQUIRE(m.specularTexture.valid());
    CHECK(m.specularTexture.texture.index() == 1);
    CHECK(m.specularTexture.texCoord == 0);
    REQUIRE(m.specularColorTexture.valid());
    CHECK(m.specularColorTexture.texture.index() == 0);
    CHECK(m.specularColorTexture.texCoord == 1);
    CHECK(m.specularColorTexture.transform.offset == glm::vec2(0.5f, 0.25f));
    CHECK(m.specularColorTexture.transform.rotation == doctest::Approx(0.5));
}

TEST_CASE("material extensions: a specular texture that does not exist is an error") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_specular": {"specularTexture": {"index": 3}})",
                              report, R"([{"sampler": 0}])");
    CHECK_FALSE(scene);
    CHECK(report.error == "material.gltf: material 0 specularTexture: texture 3 does not exist "
                          "(1 textures)");
}
