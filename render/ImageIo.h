#pragma once
// Image files through OpenImageIO. The format follows the extension: .png/.jpg/.jpeg get the
// 8-bit sRGB display image, .exr the linear HDR colour as half floats.

#include "render/Image.h"

#include <filesystem>
#include <optional>
#include <string>

namespace penumbra {

// Returns an empty string on success, else what went wrong with which file.
std::string writeImage(const std::filesystem::path& path, const RgbaImage8& display,
                       const RgbaImageF& linear);
std::string writeImage8(const std::filesystem::path& path, const RgbaImage8& image);
std::string writeImageF(const std::filesystem::path& path, const RgbaImageF& image);

// Reads any OpenImageIO format as 8-bit RGBA (alpha 255 when the file has none).
std::optional<RgbaImage8> readImage8(const std::filesystem::path& path, std::string& error);
// Reads any OpenImageIO format as float RGBA (alpha 1 when the file has none).
std::optional<RgbaImageF> readImageF(const std::filesystem::path& path, std::string& error);

} // namespace penumbra
