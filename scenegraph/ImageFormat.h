#pragma once
// Internal to the loader: which image format a texture's bytes hold, told from their first
// bytes (a GLB's images have no file name, and a URI's extension may lie).

#include <cstddef>
#include <cstdint>

namespace penumbra {

enum class ImageFormat { Unknown, Png, Jpeg, WebP, Avif, Ktx2 };

// PNG and JPEG by their signatures; WebP by its RIFF....WEBP header; AVIF by an ISO-BMFF
// `ftyp` box naming the brand avif, avis or mif1 followed by a `meta` box whose item list
// holds an `av01` item (a mif1 file may hold HEVC or other codecs instead); KTX2 by its
// 12-byte identifier.
[[nodiscard]] ImageFormat detectImageFormat(const uint8_t* bytes, size_t size);

} // namespace penumbra
