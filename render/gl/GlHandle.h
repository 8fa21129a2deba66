#pragma once
// Move-only ownership of one OpenGL object name. The empty state (id 0) needs no context, so
// empty and moved-from handles can be destroyed anywhere; a non-empty handle must be destroyed
// while its context is current (the Renderer is destroyed before the context).
//
//     GlTexture texture = GlTexture::create(GL_TEXTURE_2D);
//     texture.label("hdr-color");
//     glTextureStorage2D(texture.id(), 1, GL_RGBA16F, width, height);

#include <GL/glew.h>

#include <string_view>
#include <utility>

namespace penumbra {

template <typename Traits>
class GlHandle {
public:
    GlHandle() = default;
    explicit GlHandle(GLuint id) : mId(id) {}
    ~GlHandle() { reset(); }
    GlHandle(const GlHandle&) = delete;
    GlHandle& operator=(const GlHandle&) = delete;
    GlHandle(GlHandle&& other) noexcept : mId(std::exchange(other.mId, 0)) {}
    GlHandle& operator=(GlHandle&& other) noexcept {
        if (this != &other) {
            reset();
            mId = std::exchange(other.mId, 0);
        }
        return *this;
    }

    // Creates a new object with the DSA entry point (the target matters for textures/queries).
    template <typename... Args>
    static GlHandle create(Args... args) {
        return GlHandle(Traits::create(args...));
    }

    GLuint id() const { return mId; }
    explicit operator bool() const { return mId != 0; }
    // Gives ownership away; the handle becomes empty.
    GLuint release() { return std::exchange(mId, 0); }
    void reset() {
        if (mId)
            Traits::destroy(mId);
        mId = 0;
    }
    // A name for debuggers and KHR_debug messages.
    void label(std::string_view text) const {
        if (mId)
            glObjectLabel(Traits::kIdentifier, mId, GLsizei(text.size()), text.data());
    }

private:
    GLuint mId = 0;
};

struct BufferTraits {
    static constexpr GLenum kIdentifier = GL_BUFFER;
    static GLuint create() {
        GLuint id = 0;
        glCreateBuffers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};

struct VertexArrayTraits {
    static constexpr GLenum kIdentifier = GL_VERTEX_ARRAY;
    static GLuint create() {
        GLuint id = 0;
        glCreateVertexArrays(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};

struct TextureTraits {
    static constexpr GLenum kIdentifier = GL_TEXTURE;
    static GLuint create(GLenum target) {
        GLuint id = 0;
        glCreateTextures(target, 1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};

struct SamplerTraits {
    static constexpr GLenum kIdentifier = GL_SAMPLER;
    static GLuint create() {
        GLuint id = 0;
        glCreateSamplers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteSamplers(1, &id); }
};

struct FramebufferTraits {
    static constexpr GLenum kIdentifier = GL_FRAMEBUFFER;
    static GLuint create() {
        GLuint id = 0;
        glCreateFramebuffers(1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};

struct QueryTraits {
    static constexpr GLenum kIdentifier = GL_QUERY;
    static GLuint create(GLenum target) {
        GLuint id = 0;
        glCreateQueries(target, 1, &id);
        return id;
    }
    static void destroy(GLuint id) { glDeleteQueries(1, &id); }
};

struct ShaderTraits {
    static constexpr GLenum kIdentifier = GL_SHADER;
    static GLuint create(GLenum stage) { return glCreateShader(stage); }
    static void destroy(GLuint id) { glDeleteShader(id); }
};

struct ProgramTraits {
    static constexpr GLenum kIdentifier = GL_PROGRAM;
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};

using GlBuffer = GlHandle<BufferTraits>;
using GlVertexArray = GlHandle<VertexArrayTraits>;
using GlTexture = GlHandle<TextureTraits>;
using GlSampler = GlHandle<SamplerTraits>;
using GlFramebuffer = GlHandle<FramebufferTraits>;
using GlQuery = GlHandle<QueryTraits>;
using GlShader = GlHandle<ShaderTraits>;
using GlProgram = GlHandle<ProgramTraits>;

} // namespace penumbra
