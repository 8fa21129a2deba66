#pragma once
// A headless EGL context with GL entry points loaded, or a failed test that says why.

#include "render/platform/EglContext.h"

#include <memory>

namespace penumbra::test {

std::unique_ptr<EglContext> makeRobustnessContext();

} // namespace penumbra::test
