#pragma once
// Loads programs from the shader folder on first use and caches them by (vertex file, fragment
// file, defines). Variants are #define lists, e.g. {{"PCF_MODE", "3"}}; the same list always
// gives the same cached program.

#include "render/gl/Program.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace penumbra {

class ShaderLibrary {
public:
    // Empty folder: the build tree's shaders/ (PENUMBRA_SHADER_DIR), or $PENUMBRA_SHADER_DIR.
    explicit ShaderLibrary(std::filesystem::path folder = {});

    // Throws ShaderError (file, line, driver log) when a file is missing or does not compile.
    const Program& get(const std::string& vertexFile, const std::string& fragmentFile,
                       const std::vector<ShaderDefine>& defines = {});

    const std::filesystem::path& folder() const { return mFolder; }
    static std::filesystem::path defaultFolder();

private:
    std::filesystem::path mFolder;
    std::map<std::string, Program> mPrograms;
};

} // namespace penumbra
