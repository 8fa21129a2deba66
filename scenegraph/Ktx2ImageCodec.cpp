#include "ImageCodecs.h"
#include "Ktx2Container.h"
#include "Ktx2Decoder.h"

namespace penumbra {

DecodedImage decodeKtx2(const uint8_t* bytes, size_t size, size_t maxPixels, bool headerOnly) {
    DecodedImage out;
    Ktx2ReadResult read = readKtx2(bytes, size, maxPixels, headerOnly);
    if (!read.error.empty()) {
        out.error = "cannot decode: " + read.error;
        return out;
    }
    const Ktx2Texture& texture = read.texture;
    if (!headerOnly) {
        std::vector<Ktx2Image> images;
        const std::string problem = decodeKtx2Level(texture, 0, images);
        if (!problem.empty()) {
            out.error = "cannot decode: " + problem;
            return out;
        }
        // A glTF texture is 2D: the first layer's first face.
        out.rgba = std::move(images.front().rgba);
    }
    out.width = int(texture.width);
    out.height = int(texture.height);
    return out;
}

} // namespace penumbra
