#pragma once
// KHR_materials_variants: a file's named material sets (a shoe in three colours), switched as
// scene state, with no GL: the renderer reads each primitive's `material` as it draws.

#include "Scene.h"

#include <string>

namespace penumbra {

// Gives every primitive that maps variant `name` its material there and every other primitive
// its file material; "" restores the file's materials. Returns "" on success, else an error
// that lists the file's variants (the scene is left as it was).
[[nodiscard]] std::string selectMaterialVariant(Scene& scene, const std::string& name);

// The same by index into Scene::materialVariants; -1 restores the file's materials.
void selectMaterialVariant(Scene& scene, int variant);

// "'a', 'b', 'c'", or "none" for a file without variants.
std::string listMaterialVariants(const Scene& scene);

} // namespace penumbra
