#pragma once
// Camera paths as JSON files (format: docs/camera-paths.md, example: assets/paths/).
//
//     std::string error;
//     std::optional<CameraPath> path = loadCameraPath("assets/paths/demo_orbit.json", error);
//     if (!path) std::cerr << error << "\n"; // "demo_orbit.json: keyframe 2: field 'position':
//     ..." saveCameraPath("recorded.json", *path); // what the viewer's path recorder writes

#include "CameraPath.h"

#include <filesystem>
#include <optional>
#include <string>

namespace penumbra {

// `source` names the text in errors (a file name).
[[nodiscard]] std::optional<CameraPath>
parseCameraPath(const std::string& text, const std::string& source, std::string& error);
[[nodiscard]] std::optional<CameraPath> loadCameraPath(const std::filesystem::path& file,
                                                       std::string& error);

// Look-at keyframes keep their target, the others write their rotation. Returns "" or the error.
std::string cameraPathToJson(const CameraPath& path);
[[nodiscard]] std::string saveCameraPath(const std::filesystem::path& file, const CameraPath& path);

} // namespace penumbra
