// KHR_materials_variants: the names and mappings the loader reads, and the scene-state switch
// (scenegraph/MaterialVariants.h) with its error for a name the file does not have.

#include "scenegraph/MaterialVariants.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <string>

using namespace penumbra;

namespace {

// One triangle (positions in a data URI) whose primitive maps variants 0 and 2 to materials 1
// and 2; material 0 is the file's.
std::optional<Scene> loadVariants(LoadReport& report, const std::string& mappings =
                                                          R"([{"material": 1, "variants": [0]},
                                                              {"material": 2, "variants": [2]}])") {
    const std::string json = R"({"asset": {"version": "2.0"},
        "extensionsUsed": ["KHR_materials_variants"],
        "extensions": {"KHR_materials_variants": {"variants": [{"name": "red"}, {"name": "green"},
            {"name": "blue"}]}},
        "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
            "min": [0, 0, 0], "max": [1, 1, 0]}],
        "materials": [{"name": "file"}, {"name": "red"}, {"name": "blue"}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0,
            "extensions": {"KHR_materials_variants": {"mappings": )" +
                             mappings + R"(}}}]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})";
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(json.data()),
                                         json.size());
    return loadGltfFromMemory(bytes, ".", "variants.gltf", report);
}

MaterialId materialOf(const Scene& scene) {
    return scene.meshes.at(0).primitives.at(0).material;
}

} // namespace

TEST_CASE("material variants: names and mappings load, the file's material is drawn first") {
    LoadReport report;
    auto scene = loadVariants(report);
    INFO(report.error);
    REQUIRE(scene);
    CHECK(scene->materialVariants == std::vector<std::string>{"red", "green", "blue"});
    CHECK(scene->selectedMaterialVariant == -1);
    const Primitive& p = scene->meshes.at(0).primitives.at(0);
    CHECK(p.material.index() == 0);
    CHECK(p.fileMaterial.index() == 0);
    REQUIRE(p.variantMaterials.size() == 2);
    CHECK(p.variantMaterials[0].variant == 0);
    CHECK(p.variantMaterials[0].material.index() == 1);
    CHECK(p.variantMaterials[1].variant == 2);
    CHECK(p.variantMaterials[1].material.index() == 2);
}

TEST_CASE("material variants: selecting by name switches the primitive's material") {
    LoadReport report;
    auto scene = loadVariants(report);
    REQUIRE(scene);
    CHECK(selectMaterialVariant(*scene, "blue") == "");
    CHECK(materialOf(*scene).index() == 2);
    CHECK(scene->selectedMaterialVariant == 2);
    CHECK(selectMaterialVariant(*scene, "red") == "");
    CHECK(materialOf(*scene).index() == 1);
    // A variant that does not map this primitive: its file material.
    CHECK(selectMaterialVariant(*scene, "green") == "");
    CHECK(materialOf(*scene).index() == 0);
    CHECK(selectMaterialVariant(*scene, "blue") == "");
    CHECK(selectMaterialVariant(*scene, "") == "");
    CHECK(materialOf(*scene).index() == 0);
    CHECK(scene->selectedMaterialVariant == -1);
}

TEST_CASE("material variants: an unknown name is an error listing the file's variants") {
    LoadReport report;
    auto scene = loadVariants(report);
    REQUIRE(scene);
    CHECK(selectMaterialVariant(*scene, "blue") == "");
    CHECK(selectMaterialVariant(*scene, "purple") ==
          "material variant 'purple' is not in the file (its variants: 'red', 'green', 'blue')");
    CHECK(materialOf(*scene).index() == 2); // left as it was
    Scene empty;
    CHECK(selectMaterialVariant(empty, "red") ==
          "material variant 'red' is not in the file (its variants: none)");
}

TEST_CASE("material variants: a mapping to a variant or material that does not exist is an "
          "error") {
    LoadReport report;
    CHECK_FALSE(loadVariants(report, R"([{"material": 1, "variants": [3]}])"));
    CHECK(report.error == "variants.gltf: mesh 0 primitive 0 KHR_materials_variants mapping 0: "
                          "variant 3.000000 does not exist (3 variants)");
    LoadReport second;
    CHECK_FALSE(loadVariants(second, R"([{"material": 5, "variants": [0]}])"));
    CHECK(second.error == "variants.gltf: mesh 0 primitive 0 KHR_materials_variants mapping 0: "
                          "material 5.000000 does not exist (3 materials)");
}
