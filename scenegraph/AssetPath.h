#pragma once
// The rule for which files an asset may make the loader read: only relative paths that stay
// inside the asset's own folder, or data: URIs. Everything else is refused with the reason.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace penumbra {

// Decodes %XX escapes as URIs in glTF are percent-encoded (e.g. "Box%20With%20Spaces.bin").
std::string percentDecode(const std::string& uri);

// Empty when `uri` may be read (a data: URI, or a relative path that does not climb above the
// folder it is resolved in); otherwise what is wrong with it.
[[nodiscard]] std::string uriRefusal(const std::string& uri);

// True when `path`, with symbolic links resolved, lies inside `folder`.
[[nodiscard]] bool isInsideFolder(const std::filesystem::path& path,
                                  const std::filesystem::path& folder);

// The whole file. Throws LoadError ("file not found", "is not a regular file", its size against
// `maxBytes`, a failed read) without the path: the caller's message names it.
[[nodiscard]] std::vector<uint8_t> readFile(const std::filesystem::path& path, size_t maxBytes);

} // namespace penumbra
