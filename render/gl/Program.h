#pragma once
// A linked GLSL program built from ShaderSource files. Compile and link failures throw
// ShaderError whose message names the shader file and line (mapped back through #line) and
// carries the driver's log.

#include "render/core/ShaderSource.h"
#include "render/gl/GlHandle.h"

#include <glm/glm.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace penumbra {

class ShaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct ShaderStageSource {
    GLenum stage; // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER
    ShaderSource source;
};

// One active uniform as the driver reports it after linking (glGetActiveUniform).
struct ActiveUniform {
    std::string name; // arrays end in "[0]"
    GLenum type;      // GL_FLOAT_MAT4, GL_SAMPLER_2D_SHADOW, ...
    GLint size;       // array length, 1 otherwise
};

class Program {
public:
    Program() = default;
    // `name` is used in messages and as the debug label, e.g. "phong[PCF_MODE=2]".
    [[nodiscard]] static Program link(const std::string& name,
                                      const std::vector<ShaderStageSource>& stages);

    GLuint id() const { return mProgram.id(); }
    void use() const { glUseProgram(mProgram.id()); }

    // Uniform setters by name (-1 locations, i.e. uniforms the compiler removed, are ignored).
    GLint location(const char* name) const { return glGetUniformLocation(mProgram.id(), name); }
    // The uniforms the linked program really reads (the compiler drops unused ones).
    std::vector<ActiveUniform> activeUniforms() const;

    void set(const char* name, int value) const;
    void set(const char* name, float value) const;
    void set(const char* name, const glm::vec2& value) const;
    void set(const char* name, const glm::vec3& value) const;
    void set(const char* name, const glm::vec4& value) const;
    void set(const char* name, const glm::mat3& value) const;
    void set(const char* name, const glm::mat4& value) const;

private:
    GlProgram mProgram;
};

} // namespace penumbra
