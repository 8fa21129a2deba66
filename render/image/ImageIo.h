#pragma once
// Image files through OpenImageIO: the one reader and the one writer of render/, render/sequence,
// the programs and the tests. The written format follows the extension: .png/.jpg/.jpeg get the
// 8-bit sRGB display image, .exr the linear HDR colour as half floats. Writing creates the
// file's folder when it does not exist yet, and is atomic: the pixels go to a temporary file
// beside the image (temporaryImageName), renamed over it when complete, so a reader, or a render
// farm task killed mid-write, never meets a partial image under the real name.
//
// Errors name the file first: "out/a.png: cannot write the image: <OpenImageIO's reason>".

#include "render/image/Image.h"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace penumbra {

// What a write of `path` writes first: ".<stem>.partial-<pid><ext>" in the same folder (hidden,
// and the same extension). Left behind only when the process dies before renaming it.
inline constexpr const char* kTemporaryImageMark = ".partial-";
[[nodiscard]] std::filesystem::path temporaryImageName(const std::filesystem::path& path);
// Whether `candidate` is such a temporary file of `path`, by any process.
[[nodiscard]] bool isTemporaryImageOf(const std::filesystem::path& candidate,
                                      const std::filesystem::path& path);

// Each returns an empty string on success, else what went wrong with which file.
[[nodiscard]] std::string writeImage(const std::filesystem::path& path, const RgbaImage8& display,
                                     const RgbaImageF& linear);
[[nodiscard]] std::string writeImage8(const std::filesystem::path& path, const RgbaImage8& image);
[[nodiscard]] std::string writeImageF(const std::filesystem::path& path, const RgbaImageF& image);

// Any OpenImageIO format as 8-bit RGBA, without colour conversion: a grey file's value goes to R,
// G and B; alpha is 255 when the file has none. nullopt and `error` ("<path>: cannot read
// <what>: <reason>") when the file is missing, truncated or not an image; `what` names the
// file's role for the message ("the reference image").
[[nodiscard]] std::optional<RgbaImage8> readImage8(const std::filesystem::path& path,
                                                   std::string& error,
                                                   std::string_view what = "the image");
// The same as float RGBA (values as stored: linear for EXR; 8-bit files give 0..1).
[[nodiscard]] std::optional<RgbaImageF> readImageF(const std::filesystem::path& path,
                                                   std::string& error,
                                                   std::string_view what = "the image");

} // namespace penumbra
