#pragma once
// Decodes image bytes (files, GLB buffer views, data URIs) into RGBA8: PNG and JPEG with
// OpenImageIO, WebP (EXT_texture_webp) with libwebp, AVIF (EXT_texture_avif) with libheif,
// KTX2 (KHR_texture_basisu) with our own Basis Universal transcoder; the bytes' signature picks the
// decoder (ImageFormat.h), never a name or mimeType.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

struct DecodedImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba; // empty when only the header was read
    // Levels 1.. of a full mip chain the file carries (KTX2), each RGBA8 like `rgba`; empty
    // for the other formats, whose chain the renderer makes.
    std::vector<std::vector<uint8_t>> mipLevels;
    std::string error; // empty on success
};

// Reads the header, refuses images of more than maxPixels before allocating, then decodes
// (unless headerOnly) to 8-bit RGBA with straight (unassociated) alpha: gray becomes RGB, a
// missing alpha becomes opaque. Colour values are kept as stored; gamma and ICC chunks are
// ignored, as glTF requires.
[[nodiscard]] DecodedImage decodeImage(const uint8_t* bytes, size_t size, size_t maxPixels,
                                       bool headerOnly);

} // namespace penumbra
