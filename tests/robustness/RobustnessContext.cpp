#include "RobustnessContext.h"

#include "render/platform/GlLoader.h"

#include <doctest/doctest.h>

namespace penumbra::test {

std::unique_ptr<EglContext> makeRobustnessContext() {
    std::string error;
    auto context = EglContext::tryCreate({}, error);
    REQUIRE_MESSAGE(context, error); // no context is a failure, never a skip
    const std::string loadError = loadGlFunctions();
    REQUIRE_MESSAGE(loadError.empty(), loadError);
    return context;
}

} // namespace penumbra::test
