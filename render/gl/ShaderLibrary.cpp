#include "render/gl/ShaderLibrary.h"

#include <cstdlib>

namespace penumbra {

std::filesystem::path ShaderLibrary::defaultFolder() {
    if (const char* fromEnvironment = std::getenv("PENUMBRA_SHADER_DIR"))
        return fromEnvironment;
    return PENUMBRA_SHADER_DIR;
}

ShaderLibrary::ShaderLibrary(std::filesystem::path folder)
    : mFolder(folder.empty() ? defaultFolder() : std::move(folder)) {}

const Program& ShaderLibrary::get(const std::string& vertexFile, const std::string& fragmentFile,
                                  const std::vector<ShaderDefine>& defines) {
    std::string key = vertexFile + "+" + fragmentFile;
    std::string variant;
    for (const auto& define : defines)
        variant += (variant.empty() ? "" : ",") + define.name + "=" + define.value;
    key += "[" + variant + "]";
    if (auto found = mPrograms.find(key); found != mPrograms.end())
        return found->second;

    std::string error;
    auto vertex = ShaderSource::load(mFolder, vertexFile, defines, error);
    if (!vertex)
        throw ShaderError(error);
    auto fragment = ShaderSource::load(mFolder, fragmentFile, defines, error);
    if (!fragment)
        throw ShaderError(error);
    Program program = Program::link(
        key, {{GL_VERTEX_SHADER, std::move(*vertex)}, {GL_FRAGMENT_SHADER, std::move(*fragment)}});
    return mPrograms.emplace(key, std::move(program)).first->second;
}

} // namespace penumbra
