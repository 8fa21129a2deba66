#pragma once
// Prints the driver's KHR_debug messages (errors, undefined behaviour, performance warnings of
// medium or high severity) to stderr. Needs a debug context for most drivers to say anything
// (EglContextOptions::debug); penumbra-render turns both on with --gl-debug.

namespace penumbra {

void enableGlDebugLog();

} // namespace penumbra
