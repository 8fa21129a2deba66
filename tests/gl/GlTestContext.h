#pragma once
// The headless context every GL test renders in: created on first use and kept for the process.
// When no context can be made the calling test fails with the reason (never skips).

#include "render/Renderer.h"
#include "render/platform/EglContext.h"

namespace penumbra::test {

// Makes sure an EGL context is current with GL entry points loaded; REQUIREs success.
EglContext& requireGlContext();

} // namespace penumbra::test

namespace penumbra::test {
// Writes `image` to $PENUMBRA_TEST_DUMP/<name>.png when that variable is set (for debugging).
void dumpImage(const std::string& name, const RgbaImage8& image);
} // namespace penumbra::test
