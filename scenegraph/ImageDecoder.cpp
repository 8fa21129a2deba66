#include "ImageDecoder.h"

#include "ImageCodecs.h"
#include "ImageFormat.h"

namespace penumbra {

std::string pixelLimitProblem(int width, int height, size_t maxPixels) {
    if (size_t(width) * size_t(height) <= maxPixels)
        return {};
    return std::to_string(width) + "x" + std::to_string(height) + " pixels exceeds the limit of " +
           std::to_string(maxPixels) + " pixels";
}

DecodedImage decodeImage(const uint8_t* bytes, size_t size, size_t maxPixels, bool headerOnly) {
    switch (detectImageFormat(bytes, size)) {
    case ImageFormat::Png:
        return decodeWithOiio("image.png", bytes, size, maxPixels, headerOnly);
    case ImageFormat::Jpeg:
        return decodeWithOiio("image.jpg", bytes, size, maxPixels, headerOnly);
    case ImageFormat::WebP:
        return decodeWebp(bytes, size, maxPixels, headerOnly);
    case ImageFormat::Avif:
        return decodeAvif(bytes, size, maxPixels, headerOnly);
    case ImageFormat::Ktx2:
        return decodeKtx2(bytes, size, maxPixels, headerOnly);
    case ImageFormat::Unknown:
        break;
    }
    DecodedImage out;
    out.error = "not a PNG, JPEG, WebP, AVIF or KTX2 image (glTF 2.0 allows PNG and JPEG, "
                "EXT_texture_webp, EXT_texture_avif and KHR_texture_basisu add the others)";
    return out;
}

} // namespace penumbra
