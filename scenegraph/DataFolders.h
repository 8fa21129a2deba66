#pragma once
// Where a program finds the data files it ships with (shaders, the bundled assets). An installed
// program looks next to itself, in <prefix>/share/penumbra (the layout `cmake --install` makes:
// <prefix>/bin/penumbra-render beside <prefix>/share/penumbra/shaders); a program run from the
// build tree finds no such folder and uses the source tree it was configured from.

#include <filesystem>
#include <string_view>

namespace penumbra {

// <folder of the running executable>/../share/penumbra/<name> when that folder exists; empty
// otherwise (a build-tree program, or an executable whose path cannot be read).
std::filesystem::path installedDataFolder(std::string_view name);

// installedDataFolder(name) if there is one, else `buildTreeFolder`.
std::filesystem::path dataFolder(std::string_view name,
                                 const std::filesystem::path& buildTreeFolder);

// The bundled demo scene: <data>/assets/demo/demo.gltf of an installed program, else
// `buildTreeScene` (the source tree's copy).
std::filesystem::path bundledScene(const std::filesystem::path& buildTreeScene);

} // namespace penumbra
