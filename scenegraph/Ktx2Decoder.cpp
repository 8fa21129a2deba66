#include "Ktx2Decoder.h"

#include "Etc1sDecoder.h"
#include "UastcBlock.h"

#include <cstring>

namespace penumbra {
namespace {

// Copies a decoded 4x4 block into the image, cropping the blocks that overhang its edge.
void storeBlock(const uint8_t block[64], uint32_t blockX, uint32_t blockY, Ktx2Image& image) {
    for (uint32_t y = 0; y < 4 && blockY * 4 + y < image.height; ++y) {
        const uint32_t columns = std::min(4u, image.width - blockX * 4);
        std::memcpy(&image.rgba[(size_t(blockY * 4 + y) * image.width + blockX * 4) * 4],
                    block + y * 16, columns * 4);
    }
}

std::string decodeUastcLevel(const Ktx2Texture& texture, uint32_t level,
                             std::vector<Ktx2Image>& images) {
    const std::vector<uint8_t>& data = texture.levels[level];
    const uint32_t blocksX = (texture.levelWidth(level) + 3) / 4;
    const uint32_t blocksY = (texture.levelHeight(level) + 3) / 4;
    const size_t imageBytes = size_t(blocksX) * blocksY * 16;
    for (uint32_t i = 0; i < texture.imagesPerLevel(); ++i) {
        Ktx2Image& image = images[i];
        for (uint32_t by = 0; by < blocksY; ++by)
            for (uint32_t bx = 0; bx < blocksX; ++bx) {
                uint8_t texels[64];
                const size_t at = i * imageBytes + (size_t(by) * blocksX + bx) * 16;
                const std::string problem = decodeUastcBlock(&data[at], texels);
                if (!problem.empty())
                    return "KTX2 level " + std::to_string(level) + " image " + std::to_string(i) +
                           " block (" + std::to_string(bx) + ", " + std::to_string(by) +
                           "): " + problem;
                storeBlock(texels, bx, by, image);
            }
    }
    return {};
}

} // namespace

std::string decodeKtx2Level(const Ktx2Texture& texture, uint32_t level,
                            std::vector<Ktx2Image>& images) {
    images.assign(texture.imagesPerLevel(), {});
    for (Ktx2Image& image : images) {
        image.width = texture.levelWidth(level);
        image.height = texture.levelHeight(level);
        image.rgba.assign(size_t(image.width) * image.height * 4, 255);
    }
    if (level >= texture.levels.size())
        return "KTX2 level " + std::to_string(level) + " does not exist";
    if (texture.payload == Ktx2Payload::Uastc)
        return decodeUastcLevel(texture, level, images);
    return decodeEtc1sLevel(texture, level, images);
}

} // namespace penumbra
