#pragma once
// Internal to the loader: checks made on the raw bytes and JSON before tinygltf sees them,
// so that a hostile file is refused with a precise message instead of being half-parsed:
// the GLB container, JSON syntax, the asset version, required extensions, URIs that would
// read outside the asset's folder, bufferView ranges and declared sizes against the limits.

#include "GlbContainer.h"
#include "GltfLoader.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

// Throws LoadError for fatal problems; appends warnings (unsupported optional extensions).
// Returns the parsed document.
[[nodiscard]] nlohmann::json precheckJson(std::string_view json, const GlbChunks* glb,
                                          const LoadLimits& limits,
                                          std::vector<std::string>& warnings);

} // namespace penumbra
