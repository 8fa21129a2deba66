#pragma once
// The load limits every fuzz harness uses: small enough that a legal-but-huge declaration is
// refused quickly instead of allocating gigabytes inside the fuzzer's memory limit.

#include "scenegraph/GltfLoader.h"

#include <cstddef>

namespace penumbra::fuzz {

inline LoadOptions fuzzOptions() {
    LoadOptions options;
    options.limits.maxFileBytes = size_t(16) << 20;
    options.limits.maxImagePixels = size_t(1) << 22;
    options.limits.maxNodes = 1 << 16;
    options.limits.maxAccessorElements = size_t(1) << 20;
    return options;
}

} // namespace penumbra::fuzz
