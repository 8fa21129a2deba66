#include "ImageCodecs.h"
#include "Ktx2Container.h"
#include "Ktx2Decoder.h"

#include <algorithm>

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
        // The file's own mip chain, when it is whole (down to 1x1), for the renderer to upload
        // instead of filtering level 0 itself: the encoder filtered the chain from the source.
        uint32_t fullChain = 1;
        while (fullChain < 32 && (std::max(texture.width, texture.height) >> fullChain) != 0)
            ++fullChain;
        if (texture.levels.size() == fullChain)
            for (uint32_t level = 1; level < fullChain; ++level) {
                const std::string levelProblem = decodeKtx2Level(texture, level, images);
                if (!levelProblem.empty()) {
                    out.rgba.clear();
                    out.mipLevels.clear();
                    out.error = "cannot decode: " + levelProblem;
                    return out;
                }
                out.mipLevels.push_back(std::move(images.front().rgba));
            }
    }
    out.width = int(texture.width);
    out.height = int(texture.height);
    return out;
}

} // namespace penumbra
