#pragma once
// Internal to ImageDecoder.cpp: one decoder per library, each with decodeImage()'s contract
// (ImageDecoder.h): the size checked against maxPixels before any pixel buffer exists, then
// RGBA8 with straight alpha, rows top to bottom.

#include "ImageDecoder.h"

namespace penumbra {

// PNG and JPEG through OpenImageIO (OiioImageCodec.cpp); `name` ("image.png") picks its reader.
[[nodiscard]] DecodedImage decodeWithOiio(const char* name, const uint8_t* bytes, size_t size,
                                          size_t maxPixels, bool headerOnly);

// WebP through libwebp (WebpImageCodec.cpp): OpenImageIO 2.4's WebP reader premultiplies the
// colour by alpha and ignores oiio:UnassociatedAlpha, which glTF's straight alpha cannot take.
[[nodiscard]] DecodedImage decodeWebp(const uint8_t* bytes, size_t size, size_t maxPixels,
                                      bool headerOnly);

// AVIF through libheif (AvifImageCodec.cpp): OpenImageIO 2.4's HEIF reader decodes AVIF but
// only from a named file (it has no I/O proxy), and a GLB's images live in memory.
[[nodiscard]] DecodedImage decodeAvif(const uint8_t* bytes, size_t size, size_t maxPixels,
                                      bool headerOnly);

// KTX 2.0 with a Basis Universal payload (KHR_texture_basisu) through our own transcoder
// (Ktx2ImageCodec.cpp): the first layer and face, level 0 and, when the file holds the whole
// mip chain, the other levels in mipLevels.
[[nodiscard]] DecodedImage decodeKtx2(const uint8_t* bytes, size_t size, size_t maxPixels,
                                      bool headerOnly);

// The refusal of a width x height image over maxPixels, or "" when it fits.
[[nodiscard]] std::string pixelLimitProblem(int width, int height, size_t maxPixels);

} // namespace penumbra
