#include "render/gl/Program.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>

namespace penumbra {

namespace {

const char* stageName(GLenum stage) {
    switch (stage) {
    case GL_VERTEX_SHADER:
        return "vertex";
    case GL_FRAGMENT_SHADER:
        return "fragment";
    case GL_GEOMETRY_SHADER:
        return "geometry";
    case GL_COMPUTE_SHADER:
        return "compute";
    default:
        return "unknown";
    }
}

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

std::string programLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

} // namespace

Program Program::link(const std::string& name, const std::vector<ShaderStageSource>& stages) {
    Program program;
    program.mProgram = GlProgram::create();
    program.mProgram.label(name);
    std::vector<GlShader> shaders;
    for (const auto& stage : stages) {
        GlShader shader = GlShader::create(stage.stage);
        const char* text = stage.source.text().c_str();
        glShaderSource(shader.id(), 1, &text, nullptr);
        glCompileShader(shader.id());
        GLint ok = GL_FALSE;
        glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
        if (!ok) {
            throw ShaderError("shader compile failed: " + name + ", " + stageName(stage.stage) +
                              " stage " + stage.source.files().front() + "\n" +
                              stage.source.describeLocations(shaderLog(shader.id())));
        }
        glAttachShader(program.mProgram.id(), shader.id());
        shaders.push_back(std::move(shader));
    }
    glLinkProgram(program.mProgram.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.mProgram.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string files;
        for (const auto& stage : stages)
            files += " " + stage.source.files().front();
        std::string log = programLog(program.mProgram.id());
        // Link errors can still carry source locations (Mesa names the stage's string index).
        if (!stages.empty())
            log = stages.back().source.describeLocations(log);
        throw ShaderError("shader link failed: " + name + " (" + files + " )\n" + log);
    }
    for (const auto& shader : shaders)
        glDetachShader(program.mProgram.id(), shader.id());
    return program;
}

std::vector<ActiveUniform> Program::activeUniforms() const {
    GLint count = 0, longest = 0;
    glGetProgramiv(id(), GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(id(), GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
    std::vector<ActiveUniform> uniforms;
    std::vector<char> name(size_t(std::max(longest, 1)));
    for (GLint i = 0; i < count; ++i) {
        GLsizei length = 0;
        ActiveUniform uniform{{}, 0, 0};
        glGetActiveUniform(id(), GLuint(i), GLsizei(name.size()), &length, &uniform.size,
                           &uniform.type, name.data());
        uniform.name.assign(name.data(), size_t(length));
        uniforms.push_back(std::move(uniform));
    }
    return uniforms;
}

void Program::set(const char* name, int value) const {
    glProgramUniform1i(id(), location(name), value);
}
void Program::set(const char* name, float value) const {
    glProgramUniform1f(id(), location(name), value);
}
void Program::set(const char* name, const glm::vec2& value) const {
    glProgramUniform2fv(id(), location(name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec3& value) const {
    glProgramUniform3fv(id(), location(name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::vec4& value) const {
    glProgramUniform4fv(id(), location(name), 1, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::mat3& value) const {
    glProgramUniformMatrix3fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void Program::set(const char* name, const glm::mat4& value) const {
    glProgramUniformMatrix4fv(id(), location(name), 1, GL_FALSE, glm::value_ptr(value));
}

} // namespace penumbra
