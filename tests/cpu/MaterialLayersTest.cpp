// The layered material extensions the loader reads into Material (KHR_materials_clearcoat,
// _sheen, _volume, _iridescence, _anisotropy, _dispersion, _diffuse_transmission and
// _transmission's texture): values, defaults, range checks and the warnings that name them.

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>

using namespace penumbra;

namespace {

std::optional<Scene> loadMaterial(const std::string& extensions, LoadReport& report,
                                  const std::string& required = "") {
    const std::string json = R"({"asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_materials_clearcoat", "KHR_materials_sheen",
            "KHR_materials_volume", "KHR_materials_transmission", "KHR_materials_iridescence",
            "KHR_materials_anisotropy", "KHR_materials_dispersion",
            "KHR_materials_diffuse_transmission", "KHR_texture_transform"],
        "extensionsRequired": [)" +
                             required + R"(],
        "samplers": [{}], "textures": [{"sampler": 0}, {"sampler": 0}, {"sampler": 0}],
        "materials": [{"extensions": {)" +
                             extensions + R"(}}]})";
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(json.data()),
                                         json.size());
    auto scene = loadGltfFromMemory(bytes, ".", "layers.gltf", report);
    // The three textures have no image (a valid file needs none): a warning each, which these
    // tests are not about.
    if (scene) {
        const auto texture = [](const std::string& w) {
            return w.starts_with("layers.gltf: texture ") &&
                   w.ends_with(" has no image it can use; drawn without it");
        };
        CHECK(std::count_if(report.warnings.begin(), report.warnings.end(), texture) == 3);
        std::erase_if(report.warnings, texture);
    }
    return scene;
}

} // namespace

TEST_CASE("material layers: a material without them has the extensions' defaults") {
    LoadReport report;
    auto scene = loadMaterial("", report);
    INFO(report.error);
    REQUIRE(scene);
    const Material& m = scene->materials.at(0);
    CHECK_FALSE(m.clearcoat.present());
    CHECK(m.clearcoat.roughness == 0.0f);
    CHECK_FALSE(m.sheen.present());
    CHECK(m.volume.thicknessFactor == 0.0f);
    CHECK(m.volume.attenuationDistance == 0.0f); // infinite
    CHECK(m.volume.attenuationColor == glm::vec3(1.0f));
    CHECK(m.iridescence.ior == doctest::Approx(1.3));
    CHECK(m.iridescence.thicknessMinimum == 100.0f);
    CHECK(m.iridescence.thicknessMaximum == 400.0f);
    CHECK(m.anisotropy.strength == 0.0f);
    CHECK(m.dispersion == 0.0f);
    CHECK(m.diffuseTransmission.factor == 0.0f);
    CHECK(m.diffuseTransmission.color == glm::vec3(1.0f));
    CHECK(report.warnings.empty());
}

TEST_CASE("material layers: clearcoat's factors and its three textures") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_clearcoat": {"clearcoatFactor": 0.75,
        "clearcoatRoughnessFactor": 0.25, "clearcoatTexture": {"index": 0},
        "clearcoatRoughnessTexture": {"index": 1, "texCoord": 1},
        "clearcoatNormalTexture": {"index": 2, "scale": 0.5, "extensions":
            {"KHR_texture_transform": {"scale": [2, 3]}}}})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    const Clearcoat& c = scene->materials.at(0).clearcoat;
    CHECK(c.present());
    CHECK(c.factor == 0.75f);
    CHECK(c.roughness == 0.25f);
    REQUIRE(c.texture.valid());
    CHECK(c.texture.texture.index() == 0);
    REQUIRE(c.roughnessTexture.valid());
    CHECK(c.roughnessTexture.texture.index() == 1);
    CHECK(c.roughnessTexture.texCoord == 1);
    REQUIRE(c.normalTexture.valid());
    CHECK(c.normalTexture.texture.index() == 2);
    CHECK(c.normalTexture.scale == 0.5f);
    CHECK(c.normalTexture.transform.scale == glm::vec2(2.0f, 3.0f));
    CHECK(report.warnings.empty());
}

TEST_CASE("material layers: values outside the extensions' ranges warn and are clamped") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_clearcoat": {"clearcoatFactor": 1.5,
        "clearcoatRoughnessFactor": "rough"},
        "KHR_materials_sheen": {"sheenColorFactor": [0.5, 2, 0.25], "sheenRoughnessFactor": -1},
        "KHR_materials_volume": {"thicknessFactor": -3, "attenuationDistance": 0})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    const Material& m = scene->materials.at(0);
    CHECK(m.clearcoat.factor == 1.0f);
    CHECK(m.clearcoat.roughness == 0.0f);
    CHECK(m.sheen.color == glm::vec3(0.5f, 1.0f, 0.25f));
    CHECK(m.sheen.roughness == 0.0f);
    CHECK(m.volume.thicknessFactor == 0.0f);
    CHECK(m.volume.attenuationDistance == doctest::Approx(1e-30));
    REQUIRE(report.warnings.size() == 6);
    CHECK(report.warnings[0] == "layers.gltf: material 0: KHR_materials_clearcoat "
                                "clearcoatFactor 1.5 is outside [0, 1]; using 1");
    CHECK(report.warnings[1] == "layers.gltf: material 0: KHR_materials_clearcoat "
                                "clearcoatRoughnessFactor is not a finite number; using 0");
    CHECK(report.warnings[2] == "layers.gltf: material 0: KHR_materials_sheen "
                                "sheenColorFactor[1] 2 is outside [0, 1]; using 1");
    CHECK(report.warnings[3] == "layers.gltf: material 0: KHR_materials_sheen "
                                "sheenRoughnessFactor -1 is outside [0, 1]; using 0");
    CHECK(report.warnings[4] == "layers.gltf: material 0: KHR_materials_volume "
                                "thicknessFactor -3 is outside [0, 3.4e+38]; using 0");
    CHECK(report.warnings[5] == "layers.gltf: material 0: KHR_materials_volume "
                                "attenuationDistance 0 is outside [1e-30, 3.4e+38]; using 1e-30");
}

TEST_CASE("material layers: sheen, volume and transmission's texture") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_sheen": {"sheenColorFactor": [1, 0.5, 0.25],
        "sheenRoughnessFactor": 0.5, "sheenColorTexture": {"index": 0},
        "sheenRoughnessTexture": {"index": 1}},
        "KHR_materials_transmission": {"transmissionFactor": 0.5,
            "transmissionTexture": {"index": 2}},
        "KHR_materials_volume": {"thicknessFactor": 0.1, "thicknessTexture": {"index": 1},
            "attenuationDistance": 0.5, "attenuationColor": [0.5, 0.75, 1]})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    const Material& m = scene->materials.at(0);
    CHECK(m.sheen.present());
    CHECK(m.sheen.color == glm::vec3(1.0f, 0.5f, 0.25f));
    CHECK(m.sheen.roughness == 0.5f);
    CHECK(m.sheen.colorTexture.texture.index() == 0);
    CHECK(m.sheen.roughnessTexture.texture.index() == 1);
    CHECK(m.transmission == 0.5f);
    CHECK(m.transmissionTexture.texture.index() == 2);
    CHECK(m.volume.thicknessFactor == doctest::Approx(0.1));
    CHECK(m.volume.thicknessTexture.texture.index() == 1);
    CHECK(m.volume.attenuationDistance == 0.5f);
    CHECK(m.volume.attenuationColor == glm::vec3(0.5f, 0.75f, 1.0f));
    CHECK(m.volume.attenuates());
    CHECK(report.warnings.empty());
}

TEST_CASE("material layers: iridescence, anisotropy and dispersion load with a warning each") {
    LoadReport report;
    // Required, and still loaded: the base material is drawn, the layer named in a warning.
    auto scene = loadMaterial(R"("KHR_materials_iridescence": {"iridescenceFactor": 0.5,
        "iridescenceIor": 1.8, "iridescenceThicknessMinimum": 200,
        "iridescenceThicknessMaximum": 600, "iridescenceThicknessTexture": {"index": 0}},
        "KHR_materials_anisotropy": {"anisotropyStrength": 0.5, "anisotropyRotation": 1.5,
            "anisotropyTexture": {"index": 1}},
        "KHR_materials_dispersion": {"dispersion": 0.25})",
                              report, R"("KHR_materials_iridescence")");
    INFO(report.error);
    REQUIRE(scene);
    const Material& m = scene->materials.at(0);
    CHECK(m.iridescence.factor == 0.5f);
    CHECK(m.iridescence.ior == doctest::Approx(1.8));
    CHECK(m.iridescence.thicknessMinimum == 200.0f);
    CHECK(m.iridescence.thicknessMaximum == 600.0f);
    CHECK(m.iridescence.thicknessTexture.texture.index() == 0);
    CHECK(m.anisotropy.strength == 0.5f);
    CHECK(m.anisotropy.rotation == 1.5f);
    CHECK(m.anisotropy.texture.texture.index() == 1);
    CHECK(m.dispersion == 0.25f);
    REQUIRE(report.warnings.size() == 3);
    CHECK(report.warnings[0] ==
          "layers.gltf: material 0: KHR_materials_iridescence is not drawn (the classic model "
          "has no thin-film interference); the base material is shown");
    CHECK(report.warnings[1] == "layers.gltf: material 0: KHR_materials_anisotropy is not drawn "
                                "(the highlight stays round, with the base roughness)");
    CHECK(report.warnings[2] ==
          "layers.gltf: material 0: KHR_materials_dispersion is not drawn (transmission is "
          "blended, not refracted, so there is nothing to disperse)");
}

TEST_CASE("material layers: diffuse transmission's factor, colour and textures") {
    LoadReport report;
    auto scene = loadMaterial(R"("KHR_materials_diffuse_transmission": {
        "diffuseTransmissionFactor": 0.5, "diffuseTransmissionColorFactor": [1, 0.5, 0],
        "diffuseTransmissionTexture": {"index": 0},
        "diffuseTransmissionColorTexture": {"index": 1}})",
                              report);
    INFO(report.error);
    REQUIRE(scene);
    const DiffuseTransmission& d = scene->materials.at(0).diffuseTransmission;
    CHECK(d.factor == 0.5f);
    CHECK(d.color == glm::vec3(1.0f, 0.5f, 0.0f));
    CHECK(d.texture.texture.index() == 0);
    CHECK(d.colorTexture.texture.index() == 1);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] == "layers.gltf: material 0: KHR_materials_diffuse_transmission "
                                "diffuseTransmissionColorTexture is not sampled (the colour "
                                "factor alone)");
}

TEST_CASE("material layers: an extension texture that does not exist is an error") {
    LoadReport report;
    auto scene = loadMaterial(
        R"("KHR_materials_clearcoat": {"clearcoatFactor": 1, "clearcoatNormalTexture": {"index": 7}})",
        report);
    CHECK_FALSE(scene);
    CHECK(report.error == "layers.gltf: material 0 clearcoatNormalTexture: texture 7 does not "
                          "exist (3 textures)");
}

TEST_CASE("material layers: every extension read here is listed as supported") {
    const auto& list = supportedExtensions();
    for (const char* name :
         {"KHR_materials_clearcoat", "KHR_materials_sheen", "KHR_materials_volume",
          "KHR_materials_transmission", "KHR_materials_iridescence", "KHR_materials_anisotropy",
          "KHR_materials_dispersion", "KHR_materials_diffuse_transmission"}) {
        CAPTURE(name);
        CHECK(std::find(list.begin(), list.end(), name) != list.end());
    }
}
