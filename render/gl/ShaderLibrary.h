#pragma once
// Loads programs from the shader folder on first use and caches them by (vertex file, fragment
// file, defines). Variants are #define lists, e.g. {{"PCF_MODE", "3"}}; the same list always
// gives the same cached program. A lookup that hits the cache allocates nothing (the key is
// built in a reused buffer), so passes may call get() every frame.

#include "render/gl/Program.h"

#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

// A define spelled in place, e.g. {"VELOCITY_SOURCE", "0"}: no strings are built for it.
struct ShaderDefineView {
    std::string_view name;
    std::string_view value;
};

class ShaderLibrary {
public:
    // Empty folder: $PENUMBRA_SHADER_DIR, else an installed program's <prefix>/share/penumbra/
    // shaders, else the source tree's shaders/ (PENUMBRA_SHADER_DIR; scenegraph/DataFolders.h).
    explicit ShaderLibrary(std::filesystem::path folder = {});

    // Throws ShaderError (file, line, driver log) when a file is missing or does not compile.
    const Program& get(std::string_view vertexFile, std::string_view fragmentFile,
                       const std::vector<ShaderDefine>& defines = {});
    const Program& get(std::string_view vertexFile, std::string_view fragmentFile,
                       std::initializer_list<ShaderDefineView> defines);

    const std::filesystem::path& folder() const { return mFolder; }
    static std::filesystem::path defaultFolder();
    size_t programCount() const { return mPrograms.size(); }

private:
    template <typename Defines>
    const Program& lookup(std::string_view vertexFile, std::string_view fragmentFile,
                          const Defines& defines);

    std::filesystem::path mFolder;
    std::map<std::string, Program, std::less<>> mPrograms;
    std::string mKey; // reused for every lookup
};

} // namespace penumbra
