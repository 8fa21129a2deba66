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
