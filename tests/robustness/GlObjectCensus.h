#pragma once
// Counts the OpenGL objects alive in the current context by asking the driver (glIsBuffer,
// glIsTexture, ...) about every name up to a bound. It is independent of the renderer's own
// RAII wrappers, so it catches objects they forgot as well as objects created behind them.

#include <array>
#include <string>

namespace penumbra::test {

struct GlObjectCensus {
    static constexpr const char* kKinds[] = {"buffers",       "textures", "framebuffers",
                                             "vertex arrays", "samplers", "queries",
                                             "programs",      "shaders"};
    std::array<size_t, 8> counts{};

    size_t total() const;
    std::string describe() const;
    bool operator==(const GlObjectCensus&) const = default;
};

// Probes names 1..maxName of every kind (drivers hand out small names first).
GlObjectCensus takeGlCensus(unsigned maxName = 1u << 15);

} // namespace penumbra::test
