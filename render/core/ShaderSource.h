#pragma once
// GLSL source text assembled from files: the #version line, the variant's #defines, then the
// file with every `#include "common/x.glsl"` replaced by that file's text. Each piece is
// preceded by `#line <n> <file index>`, so the driver's messages point at (file index, line)
// and describeLocations() turns them back into file names. Pure text: no GL here, so it is
// tested on the CPU.
//
//     std::string error;
//     auto source = ShaderSource::load(shaderDir, "phong.frag", {{"PCF_MODE", "2"}}, error);
//     if (!source) throw std::runtime_error(error);
//     glShaderSource(shader, 1, source->text().c_str(), nullptr);

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

struct ShaderDefine {
    std::string name;
    std::string value; // may be empty ("#define NAME")
};

class ShaderSource {
public:
    static constexpr const char* kVersionLine = "#version 450 core";

    // Reads `root / file` and resolves includes relative to `root`. An include cycle, a missing
    // file or a malformed #include gives nullopt and an error "<file>:<line>: <what>".
    [[nodiscard]] static std::optional<ShaderSource> load(const std::filesystem::path& root,
                                                          const std::string& file,
                                                          const std::vector<ShaderDefine>& defines,
                                                          std::string& error);

    const std::string& text() const { return mText; }
    // The files that make up the text, in #line index order (index 0 is the main file).
    const std::vector<std::string>& files() const { return mFiles; }

    // Rewrites a driver log so each "0:12(5): error" (Mesa) or "0(12) : error" (NVIDIA) line
    // starts with "phong.frag:12: ". Unrecognised lines are kept as they are.
    std::string describeLocations(const std::string& driverLog) const;

private:
    std::string mText;
    std::vector<std::string> mFiles;
};

} // namespace penumbra
