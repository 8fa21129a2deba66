#pragma once
// Internal to the loader: the binary glTF container (glTF 2.0, 4.4). Splits a GLB into its
// JSON and BIN chunks with the glTF-Validator's rules: the JSON chunk first, at most one of
// each, every chunk length a multiple of 4 and inside the file; unknown chunks and bytes
// after the declared length are warnings, as the validator has them.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

struct GlbChunks {
    std::string_view json;
    std::span<const uint8_t> bin;
    bool hasBin = false;
};

// Throws LoadError for a broken container; appends warnings for what the validator only warns
// about. The chunks point into `bytes`.
[[nodiscard]] GlbChunks splitGlb(const std::vector<uint8_t>& bytes,
                                 std::vector<std::string>& warnings);

} // namespace penumbra
