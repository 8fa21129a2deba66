#include "GlTestContext.h"

#include "render/platform/GlLoader.h"

#include <doctest/doctest.h>

#include <memory>

namespace penumbra::test {

EglContext& requireGlContext() {
    static std::unique_ptr<EglContext> context;
    static std::string error;
    if (!context && error.empty()) {
        context = EglContext::tryCreate({}, error);
        if (context)
            error = loadGlFunctions();
    }
    INFO("OpenGL context: " << error);
    REQUIRE(error.empty());
    REQUIRE(context != nullptr);
    REQUIRE(context->makeCurrent());
    return *context;
}

} // namespace penumbra::test

#include "render/image/ImageIo.h"

#include <cstdlib>

namespace penumbra::test {
void dumpImage(const std::string& name, const RgbaImage8& image) {
    if (const char* folder = std::getenv("PENUMBRA_TEST_DUMP"))
        if (std::string error = writeImage8(std::filesystem::path(folder) / (name + ".png"), image);
            !error.empty())
            MESSAGE("PENUMBRA_TEST_DUMP: " << error);
}
} // namespace penumbra::test
