#pragma once
// Loads a .gltf (external or data-URI buffers and images) or .glb file into a Scene.
//
//     LoadReport report;
//     std::optional<Scene> scene = loadGltf("model.glb", report);
//     for (auto& w : report.warnings) std::cerr << "warning: " << w << "\n";
//     if (!scene) std::cerr << report.error << "\n";
//
// The loader never throws for bad data and never reads outside the file's folder: external
// URIs that are absolute, use a scheme other than data:, or climb out with ".." are refused.
// Unknown extensions in extensionsRequired are errors; unknown optional ones are warnings.

#include "LoadProgress.h"
#include "Scene.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace penumbra {

// Limits checked before anything is allocated, so a hostile file cannot exhaust memory.
struct LoadLimits {
    size_t maxFileBytes = size_t(2) << 30;   // the .gltf/.glb and each external file
    size_t maxImagePixels = size_t(1) << 28; // width * height of one image (16384^2)
    size_t maxNodes = 1'000'000;
    size_t maxAccessorElements = size_t(1) << 28;
};

struct LoadOptions {
    LoadLimits limits;
    bool decodeImages = true; // false: keep image sizes only (fast summaries)
    // Optional: updated as the load goes (LoadProgress.h); its requestCancel() stops the load.
    LoadProgress* progress = nullptr;
};

struct LoadReport {
    std::string error;                 // empty on success
    std::vector<std::string> warnings; // each prefixed with the file name
};

std::optional<Scene> loadGltf(const std::filesystem::path& path, LoadReport& report,
                              const LoadOptions& options = {});

// The same from bytes already in memory (an embedded asset, a network payload, a fuzzer's
// input). External URIs resolve inside `folder`; `name` (its extension tells .glb from .gltf
// when the magic is damaged) prefixes the messages.
std::optional<Scene> loadGltfFromMemory(std::span<const uint8_t> bytes,
                                        const std::filesystem::path& folder,
                                        const std::string& name, LoadReport& report,
                                        const LoadOptions& options = {});

// The extensions the loader understands (all others are reported as unsupported).
const std::vector<std::string>& supportedExtensions();

} // namespace penumbra
