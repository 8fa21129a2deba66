#pragma once
// Internal to the loader: decodes RFC 2397 data URIs ("data:[<media type>][;base64],<data>").
// tinygltf 2.7 only knows seven base64 media types and treats any other data URI as a file
// name ("File not found"); this accepts every media type, and percent-encoded data as well
// as base64.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace penumbra {

struct DataUri {
    std::string mediaType; // "" when the URI gives none (RFC 2397: text/plain)
    std::vector<uint8_t> bytes;
    std::string error; // empty on success: what is wrong with the URI
};

// `uri` must start with "data:". `maxBytes` bounds the decoded size.
[[nodiscard]] DataUri decodeDataUri(const std::string& uri, size_t maxBytes);

// Standard base64 with padding (RFC 4648), for the tools and tests that write data URIs.
std::string encodeBase64(std::span<const uint8_t> bytes);

} // namespace penumbra
