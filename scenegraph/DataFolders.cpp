#include "scenegraph/DataFolders.h"

#include <system_error>

namespace penumbra {

namespace fs = std::filesystem;

std::filesystem::path installedDataFolder(std::string_view name) {
    std::error_code error;
    // Linux names the running executable here; the installed layout is found from it, so a
    // prefix can be moved or unpacked anywhere (a .deb, a tarball, a CI cache).
    const fs::path executable = fs::read_symlink("/proc/self/exe", error);
    if (error)
        return {};
    const fs::path folder = executable.parent_path().parent_path() / "share" / "penumbra" / name;
    return fs::is_directory(folder, error) ? folder.lexically_normal() : fs::path{};
}

std::filesystem::path dataFolder(std::string_view name, const fs::path& buildTreeFolder) {
    fs::path installed = installedDataFolder(name);
    return installed.empty() ? buildTreeFolder : installed;
}

std::filesystem::path bundledScene(const fs::path& buildTreeScene) {
    const fs::path assets = installedDataFolder("assets");
    return assets.empty() ? buildTreeScene : assets / "demo" / "demo.gltf";
}

} // namespace penumbra
