#include "MaterialVariants.h"

#include <algorithm>

namespace penumbra {

void selectMaterialVariant(Scene& scene, int variant) {
    for (Mesh& mesh : scene.meshes)
        for (Primitive& p : mesh.primitives) {
            p.material = p.fileMaterial;
            for (const VariantMaterial& mapping : p.variantMaterials)
                if (int(mapping.variant) == variant)
                    p.material = mapping.material;
        }
    scene.selectedMaterialVariant = variant;
}

std::string listMaterialVariants(const Scene& scene) {
    if (scene.materialVariants.empty())
        return "none";
    std::string list;
    for (const std::string& name : scene.materialVariants)
        list += (list.empty() ? "'" : ", '") + name + "'";
    return list;
}

std::string selectMaterialVariant(Scene& scene, const std::string& name) {
    if (name.empty()) {
        selectMaterialVariant(scene, -1);
        return {};
    }
    const auto& names = scene.materialVariants;
    const auto found = std::find(names.begin(), names.end(), name);
    if (found == names.end())
        return "material variant '" + name +
               "' is not in the file (its variants: " + listMaterialVariants(scene) + ")";
    selectMaterialVariant(scene, int(found - names.begin()));
    return {};
}

} // namespace penumbra
