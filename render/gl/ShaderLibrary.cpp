#include "render/gl/ShaderLibrary.h"

#include "scenegraph/DataFolders.h"

#include <cstdlib>

namespace penumbra {

std::filesystem::path ShaderLibrary::defaultFolder() {
    if (const char* fromEnvironment = std::getenv("PENUMBRA_SHADER_DIR"))
        return fromEnvironment;
    return dataFolder("shaders", PENUMBRA_SHADER_DIR);
}

ShaderLibrary::ShaderLibrary(std::filesystem::path folder)
    : mFolder(folder.empty() ? defaultFolder() : std::move(folder)) {}

const Program& ShaderLibrary::get(std::string_view vertexFile, std::string_view fragmentFile,
                                  const std::vector<ShaderDefine>& defines) {
    return lookup(vertexFile, fragmentFile, defines);
}

const Program& ShaderLibrary::get(std::string_view vertexFile, std::string_view fragmentFile,
                                  std::initializer_list<ShaderDefineView> defines) {
    return lookup(vertexFile, fragmentFile, defines);
}

template <typename Defines>
const Program& ShaderLibrary::lookup(std::string_view vertexFile, std::string_view fragmentFile,
                                     const Defines& defines) {
    // Key "vert+frag[NAME=value,...]", e.g. "phong.vert+phong.frag[PCF_MODE=2]".
    mKey.clear();
    mKey.append(vertexFile).append("+").append(fragmentFile).append("[");
    bool first = true;
    for (const auto& define : defines) {
        if (!first)
            mKey.append(",");
        first = false;
        mKey.append(define.name).append("=").append(define.value);
    }
    mKey.append("]");
    if (auto found = mPrograms.find(std::string_view(mKey)); found != mPrograms.end())
        return found->second;

    std::vector<ShaderDefine> owned;
    for (const auto& define : defines)
        owned.push_back({std::string(define.name), std::string(define.value)});
    std::string error;
    auto vertex = ShaderSource::load(mFolder, std::string(vertexFile), owned, error);
    if (!vertex)
        throw ShaderError(error);
    auto fragment = ShaderSource::load(mFolder, std::string(fragmentFile), owned, error);
    if (!fragment)
        throw ShaderError(error);
    Program program = Program::link(
        mKey, {{GL_VERTEX_SHADER, std::move(*vertex)}, {GL_FRAGMENT_SHADER, std::move(*fragment)}});
    return mPrograms.emplace(mKey, std::move(program)).first->second;
}

} // namespace penumbra
