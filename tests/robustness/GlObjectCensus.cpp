#include "GlObjectCensus.h"

#include <GL/glew.h>

#include <numeric>

namespace penumbra::test {

size_t GlObjectCensus::total() const {
    return std::accumulate(counts.begin(), counts.end(), 0u);
}

std::string GlObjectCensus::describe() const {
    std::string out;
    for (size_t i = 0; i < counts.size(); ++i)
        out += (i ? ", " : "") + std::to_string(counts[i]) + " " + kKinds[i];
    return out;
}

GlObjectCensus takeGlCensus(unsigned maxName) {
    using IsFunction = GLboolean(GLAPIENTRY*)(GLuint);
    const IsFunction probes[] = {glIsBuffer,  glIsTexture, glIsFramebuffer, glIsVertexArray,
                                 glIsSampler, glIsQuery,   glIsProgram,     glIsShader};
    GlObjectCensus census;
    for (size_t kind = 0; kind < census.counts.size(); ++kind)
        for (GLuint name = 1; name <= maxName; ++name)
            census.counts[kind] += probes[kind](name) == GL_TRUE;
    glGetError(); // glIsProgram/glIsShader on foreign names may set nothing; clear regardless
    return census;
}

} // namespace penumbra::test
