// The material-extension test files (tests/data/materials, written by glTF Transform): what the
// loader reads from another writer's output, value by value, and the warnings it gives.

#include "scenegraph/GltfLoader.h"
#include "scenegraph/MaterialVariants.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <string>

using namespace penumbra;

namespace {

Scene loadTestFile(const std::string& name, LoadReport& report) {
    const auto path = std::filesystem::path(PENUMBRA_TEST_DATA_DIR) / "materials" / name;
    LoadOptions options;
    options.decodeImages = false;
    auto scene = loadGltf(path, report, options);
    INFO(report.error);
    REQUIRE(scene);
    return std::move(*scene);
}

} // namespace

TEST_CASE("material test files: clearcoat, sheen, transmission and volume as written") {
    LoadReport report;
    const Scene coat = loadTestFile("ClearcoatSphere.gltf", report);
    CHECK(coat.materials.at(0).clearcoat.factor == 1.0f);
    CHECK(coat.materials.at(0).clearcoat.roughness == doctest::Approx(0.1));
    const Scene sheen = loadTestFile("SheenSphere.gltf", report);
    CHECK(sheen.materials.at(0).sheen.color == glm::vec3(1.0f, 0.6f, 0.8f));
    CHECK(sheen.materials.at(0).sheen.roughness == 0.5f);
    const Scene glass = loadTestFile("TransmissionVolumeSphere.gltf", report);
    const Material& g = glass.materials.at(0);
    CHECK(g.transmission == 1.0f);
    CHECK(g.volume.thicknessFactor == 1.0f);
    CHECK(g.volume.attenuationDistance == 1.0f);
    CHECK(g.volume.attenuationColor == glm::vec3(0.9f, 0.5f, 0.2f));
    CHECK(g.drawnBlended());
    CHECK_FALSE(glass.materials.at(1).drawnBlended());
    const Scene leaf = loadTestFile("DiffuseTransmissionSphere.gltf", report);
    CHECK(leaf.materials.at(0).diffuseTransmission.factor == 0.5f);
    CHECK(leaf.materials.at(0).diffuseTransmission.color == glm::vec3(1.0f, 0.9f, 0.3f));
    CHECK(report.warnings.empty());
}

TEST_CASE("material test files: the variants sphere switches by name") {
    LoadReport report;
    Scene scene = loadTestFile("VariantsSphere.gltf", report);
    CHECK(scene.materialVariants == std::vector<std::string>{"red", "green", "blue"});
    const auto material = [&] {
        return scene.materials.at(scene.meshes.at(0).primitives.at(0).material.index()).name;
    };
    CHECK(material() == "grey");
    CHECK(selectMaterialVariant(scene, "blue") == "");
    CHECK(material() == "blue");
    CHECK(selectMaterialVariant(scene, "green") == "");
    CHECK(material() == "grey");
    CHECK(selectMaterialVariant(scene, "red") == "");
    CHECK(material() == "red");
}

TEST_CASE("material test files: iridescence (required), anisotropy and dispersion load, named "
          "in warnings") {
    LoadReport report;
    const Scene scene = loadTestFile("UnshownLayersSphere.gltf", report);
    const Material& m = scene.materials.at(0);
    CHECK(m.iridescence.factor == 1.0f);
    CHECK(m.iridescence.ior == doctest::Approx(1.8));
    CHECK(m.anisotropy.strength == doctest::Approx(0.6));
    CHECK(m.anisotropy.rotation == doctest::Approx(0.5));
    CHECK(m.dispersion == doctest::Approx(0.2));
    REQUIRE(report.warnings.size() == 3);
    CHECK(report.warnings[0].find("KHR_materials_iridescence is not drawn") != std::string::npos);
    CHECK(report.warnings[1].find("KHR_materials_anisotropy is not drawn") != std::string::npos);
    CHECK(report.warnings[2].find("KHR_materials_dispersion is not drawn") != std::string::npos);
}
