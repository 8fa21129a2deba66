#include "render/core/ShaderSource.h"

#include <fstream>
#include <regex>
#include <sstream>

namespace penumbra {

namespace {

struct Assembler {
    std::filesystem::path root;
    std::vector<std::string> files;
    std::vector<std::string> stack; // includes being expanded, to detect cycles
    std::string out;
    std::string error;

    bool append(const std::string& file, const std::string& includedFrom, int includeLine) {
        for (const auto& open : stack) {
            if (open == file) {
                error = includedFrom + ":" + std::to_string(includeLine) + ": #include \"" + file +
                        "\" forms a cycle";
                return false;
            }
        }
        std::ifstream in(root / file);
        if (!in) {
            error = includedFrom.empty()
                        ? "cannot open shader file " + (root / file).string()
                        : includedFrom + ":" + std::to_string(includeLine) +
                              ": cannot open included file " + (root / file).string();
            return false;
        }
        const int index = int(files.size());
        files.push_back(file);
        stack.push_back(file);
        out += "#line 1 " + std::to_string(index) + "\n";

        static const std::regex includePattern(R"(^\s*#\s*include\s*(.*)$)");
        static const std::regex quotedPattern(R"re(^"([^"]+)"\s*(//.*)?$)re");
        std::string line;
        int lineNumber = 0;
        while (std::getline(in, line)) {
            ++lineNumber;
            std::smatch match;
            if (!std::regex_match(line, match, includePattern)) {
                out += line;
                out += '\n';
                continue;
            }
            std::string argument = match[1].str();
            std::smatch quoted;
            if (!std::regex_match(argument, quoted, quotedPattern)) {
                error = file + ":" + std::to_string(lineNumber) +
                        ": malformed #include (expected #include \"common/name.glsl\")";
                return false;
            }
            if (!append(quoted[1].str(), file, lineNumber))
                return false;
            // Back in this file: the next line is lineNumber + 1.
            out += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(index) + "\n";
        }
        stack.pop_back();
        return true;
    }
};

} // namespace

std::optional<ShaderSource> ShaderSource::load(const std::filesystem::path& root,
                                               const std::string& file,
                                               const std::vector<ShaderDefine>& defines,
                                               std::string& error) {
    Assembler assembler;
    assembler.root = root;
    assembler.out = std::string(kVersionLine) + "\n";
    for (const auto& define : defines) {
        assembler.out += "#define " + define.name;
        if (!define.value.empty())
            assembler.out += " " + define.value;
        assembler.out += "\n";
    }
    if (!assembler.append(file, "", 0)) {
        error = assembler.error;
        return std::nullopt;
    }
    ShaderSource source;
    source.mText = std::move(assembler.out);
    source.mFiles = std::move(assembler.files);
    return source;
}

std::string ShaderSource::describeLocations(const std::string& driverLog) const {
    // Mesa: "0:12(5): error: ...", NVIDIA: "0(12) : error C1008: ...".
    static const std::regex mesaPattern(R"(^(\d+):(\d+)\(\d+\))");
    static const std::regex nvidiaPattern(R"(^(\d+)\((\d+)\))");
    std::istringstream in(driverLog);
    std::string line, result;
    while (std::getline(in, line)) {
        std::smatch match;
        if (std::regex_search(line, match, mesaPattern) ||
            std::regex_search(line, match, nvidiaPattern)) {
            const size_t index = std::stoul(match[1].str());
            const std::string name = index < mFiles.size() ? mFiles[index] : "?";
            result += name + ":" + match[2].str() + ": ";
        }
        result += line + "\n";
    }
    return result;
}

} // namespace penumbra
