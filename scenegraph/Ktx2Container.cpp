#include "Ktx2Container.h"

#include <cstring>
#include <zstd.h>

namespace penumbra {
namespace {

constexpr uint8_t kIdentifier[12] = {0xAB, 'K',  'T',  'X',  ' ',  '2',
                                     '0',  0xBB, '\r', '\n', 0x1A, '\n'};
constexpr size_t kHeaderBytes = 80;     // identifier, nine uint32 fields, the index
constexpr size_t kLevelIndexEntry = 24; // byteOffset, byteLength, uncompressedByteLength
constexpr uint32_t kModelEtc1s = 163;   // KHR_DF_MODEL_ETC1S (Khronos Data Format 1.3)
constexpr uint32_t kModelUastc = 166;   // KHR_DF_MODEL_UASTC
constexpr uint32_t kTransferSrgb = 2;   // KHR_DF_TRANSFER_SRGB
constexpr size_t kUastcBlockBytes = 16;

uint16_t read16(const uint8_t* p) {
    return uint16_t(p[0] | p[1] << 8);
}
uint32_t read32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint64_t read64(const uint8_t* p) {
    return uint64_t(read32(p)) | uint64_t(read32(p + 4)) << 32;
}

// Whether [offset, offset + length) lies inside a buffer of `size` bytes, without overflow.
bool fits(uint64_t offset, uint64_t length, uint64_t size) {
    return offset <= size && length <= size - offset;
}

std::string rangeProblem(const std::string& what, uint64_t offset, uint64_t length, uint64_t size) {
    return "KTX2 " + what + " (offset " + std::to_string(offset) + ", length " +
           std::to_string(length) + ") runs past the " + std::to_string(size) + " bytes it lies in";
}

// The Data Format Descriptor's basic block: colour model, transfer function, channels.
std::string readDfd(const uint8_t* dfd, size_t length, Ktx2Texture& texture) {
    if (length < 4 + 24)
        return "KTX2 dfdByteLength " + std::to_string(length) +
               " is too short for a basic descriptor block (28 bytes)";
    if (read32(dfd) != length)
        return "KTX2 DFD dfdTotalSize " + std::to_string(read32(dfd)) +
               " differs from dfdByteLength " + std::to_string(length);
    const uint8_t* block = dfd + 4;
    const uint32_t vendorAndType = read32(block);
    if (vendorAndType != 0)
        return "KTX2 DFD first block is vendor " + std::to_string(vendorAndType & 0x1FFFF) +
               " type " + std::to_string(vendorAndType >> 17) +
               ", not the Khronos basic descriptor block";
    const uint32_t blockSize = read16(block + 6);
    if (blockSize < 24 || blockSize > length - 4 || (blockSize - 24) % 16 != 0)
        return "KTX2 DFD descriptorBlockSize " + std::to_string(blockSize) +
               " is not 24 + 16 per sample inside the DFD's " + std::to_string(length) + " bytes";
    const uint32_t model = block[8];
    const uint32_t transfer = block[10];
    const uint32_t samples = (blockSize - 24) / 16;
    texture.srgb = transfer == kTransferSrgb;
    auto channel = [&](uint32_t sample) { return block[24 + 16 * sample + 3] & 0x0F; };
    if (model == kModelEtc1s) {
        texture.payload = Ktx2Payload::Etc1s;
        if (samples != 1 && samples != 2)
            return "KTX2 DFD has " + std::to_string(samples) +
                   " samples; ETC1S has 1 (RGB) or 2 (RGB, alpha)";
        // Channel ids of KHR_DF_MODEL_ETC1S: RGB 0, RRR 3, GGG 4, AAA 15.
        const uint32_t first = channel(0);
        if (first != 0 && first != 3 && first != 4)
            return "KTX2 DFD ETC1S sample 0 channel " + std::to_string(first) +
                   " is not RGB, RRR or GGG";
        if (samples == 2 && channel(1) != 15 && channel(1) != 4)
            return "KTX2 DFD ETC1S sample 1 channel " + std::to_string(channel(1)) +
                   " is not AAA or GGG";
        texture.hasAlpha = samples == 2;
    } else if (model == kModelUastc) {
        texture.payload = Ktx2Payload::Uastc;
        if (samples != 1)
            return "KTX2 DFD has " + std::to_string(samples) + " samples; UASTC has 1";
        // Channel ids of KHR_DF_MODEL_UASTC: RGB 0, RGBA 3, RRR 4, RRRG 5, RG 6.
        const uint32_t id = channel(0);
        if (id != 0 && id != 3 && id != 4 && id != 5 && id != 6)
            return "KTX2 DFD UASTC channel " + std::to_string(id) +
                   " is not RGB, RGBA, RRR, RRRG or RG";
        texture.hasAlpha = id == 3 || id == 5;
    } else {
        return "KTX2 DFD colorModel " + std::to_string(model) +
               " is neither ETC1S (163) nor UASTC (166), the payloads of KHR_texture_basisu";
    }
    return {};
}

std::string readKeyValues(const uint8_t* data, size_t length, Ktx2Texture& texture) {
    size_t at = 0;
    while (at + 4 <= length) {
        const uint32_t pairLength = read32(data + at);
        if (!fits(at + 4, pairLength, length))
            return rangeProblem("key/value entry at " + std::to_string(at), at + 4, pairLength,
                                length);
        const char* pair = reinterpret_cast<const char*>(data + at + 4);
        const void* nul = std::memchr(pair, 0, pairLength);
        if (!nul)
            return "KTX2 key/value entry at " + std::to_string(at) + " has no NUL after its key";
        const size_t keyLength = size_t(static_cast<const char*>(nul) - pair);
        texture.keyValues.emplace_back(
            std::string(pair, keyLength),
            std::string(pair + keyLength + 1, pairLength - keyLength - 1));
        at += 4 + ((size_t(pairLength) + 3) & ~size_t(3));
    }
    return {};
}

std::string readBasisLzGlobals(const uint8_t* data, size_t length, uint32_t imageCount,
                               BasisLzGlobals& globals) {
    constexpr size_t kGlobalHeader = 20;
    constexpr size_t kImageDesc = 20;
    if (length < kGlobalHeader)
        return "KTX2 sgdByteLength " + std::to_string(length) +
               " is too short for the BasisLZ global header (20 bytes)";
    globals.endpointCount = read16(data);
    globals.selectorCount = read16(data + 2);
    const uint64_t endpointsLength = read32(data + 4);
    const uint64_t selectorsLength = read32(data + 8);
    const uint64_t tablesLength = read32(data + 12);
    const uint64_t extendedLength = read32(data + 16);
    const uint64_t expected = kGlobalHeader + uint64_t(imageCount) * kImageDesc + endpointsLength +
                              selectorsLength + tablesLength + extendedLength;
    if (expected != length)
        return "KTX2 BasisLZ global data is " + std::to_string(length) + " bytes but its " +
               std::to_string(imageCount) + " image descriptions and lengths (endpoints " +
               std::to_string(endpointsLength) + ", selectors " + std::to_string(selectorsLength) +
               ", tables " + std::to_string(tablesLength) + ", extended " +
               std::to_string(extendedLength) + ") make " + std::to_string(expected);
    if (globals.endpointCount == 0 || globals.selectorCount == 0)
        return "KTX2 BasisLZ endpointCount " + std::to_string(globals.endpointCount) +
               " / selectorCount " + std::to_string(globals.selectorCount) + " must not be 0";
    const uint8_t* at = data + kGlobalHeader;
    for (uint32_t i = 0; i < imageCount; ++i, at += kImageDesc)
        globals.images.push_back(
            {read32(at), read32(at + 4), read32(at + 8), read32(at + 12), read32(at + 16)});
    globals.endpoints.assign(at, at + endpointsLength);
    at += endpointsLength;
    globals.selectors.assign(at, at + selectorsLength);
    at += selectorsLength;
    globals.tables.assign(at, at + tablesLength);
    return {};
}

} // namespace

bool hasKtx2Identifier(const uint8_t* bytes, size_t size) {
    return size >= sizeof kIdentifier && std::memcmp(bytes, kIdentifier, sizeof kIdentifier) == 0;
}

Ktx2ReadResult readKtx2(const uint8_t* bytes, size_t size, size_t maxPixels, bool headerOnly) {
    Ktx2ReadResult result;
    Ktx2Texture& texture = result.texture;
    std::string& error = result.error;
    if (!hasKtx2Identifier(bytes, size)) {
        error = "KTX2 identifier missing (not a KTX 2.0 file)";
        return result;
    }
    if (size < kHeaderBytes) {
        error = "KTX2 header needs 80 bytes, the file has " + std::to_string(size);
        return result;
    }
    const uint8_t* h = bytes + 12;
    const uint32_t vkFormat = read32(h);
    const uint32_t typeSize = read32(h + 4);
    texture.width = read32(h + 8);
    texture.height = read32(h + 12);
    const uint32_t depth = read32(h + 16);
    const uint32_t layerCount = read32(h + 20);
    const uint32_t faceCount = read32(h + 24);
    const uint32_t levelCount = read32(h + 28);
    const uint32_t scheme = read32(h + 32);
    const uint32_t dfdOffset = read32(h + 36);
    const uint32_t dfdLength = read32(h + 40);
    const uint32_t kvdOffset = read32(h + 44);
    const uint32_t kvdLength = read32(h + 48);
    const uint64_t sgdOffset = read64(h + 52);
    const uint64_t sgdLength = read64(h + 60);

    if (vkFormat != 0) {
        error = "KTX2 vkFormat " + std::to_string(vkFormat) +
                " is not VK_FORMAT_UNDEFINED (0), which a Basis Universal payload needs";
        return result;
    }
    if (typeSize != 1) {
        error = "KTX2 typeSize " + std::to_string(typeSize) + " is not 1 (block-compressed data)";
        return result;
    }
    if (texture.width == 0 || texture.height == 0) {
        error = "KTX2 pixelWidth x pixelHeight " + std::to_string(texture.width) + "x" +
                std::to_string(texture.height) + " is empty (KHR_texture_basisu is 2D)";
        return result;
    }
    if (depth != 0) {
        error = "KTX2 pixelDepth " + std::to_string(depth) +
                " makes a 3D texture, which KHR_texture_basisu does not allow";
        return result;
    }
    if (faceCount != 1 && faceCount != 6) {
        error = "KTX2 faceCount " + std::to_string(faceCount) + " is neither 1 nor 6";
        return result;
    }
    if (faceCount == 6 && texture.width != texture.height) {
        error = "KTX2 cube map faces are " + std::to_string(texture.width) + "x" +
                std::to_string(texture.height) + ", not square";
        return result;
    }
    texture.faces = faceCount;
    texture.layers = std::max(1u, layerCount);
    const uint32_t longest = std::max(texture.width, texture.height);
    uint32_t fullChain = 1; // floor(log2(longest)) + 1 (a shift by 32 would be undefined)
    while (fullChain < 32 && (longest >> fullChain) != 0)
        ++fullChain;
    const uint32_t levels = std::max(1u, levelCount);
    if (levels > fullChain) {
        error = "KTX2 levelCount " + std::to_string(levelCount) + " exceeds the " +
                std::to_string(fullChain) + " levels a " + std::to_string(texture.width) + "x" +
                std::to_string(texture.height) + " texture has";
        return result;
    }
    const uint64_t texels =
        uint64_t(texture.width) * texture.height * texture.faces * texture.layers;
    if (texels > maxPixels) {
        error = "KTX2 " + std::to_string(texture.width) + "x" + std::to_string(texture.height) +
                " x " + std::to_string(texture.layers) + " layers x " +
                std::to_string(texture.faces) + " faces = " + std::to_string(texels) +
                " pixels exceeds the limit of " + std::to_string(maxPixels) + " pixels";
        return result;
    }
    if (scheme > 2) {
        error = "KTX2 supercompressionScheme " + std::to_string(scheme) +
                " is not none (0), BasisLZ (1) or Zstandard (2)";
        return result;
    }
    texture.supercompression = Ktx2Supercompression(scheme);

    if (!fits(dfdOffset, dfdLength, size)) {
        error = rangeProblem("DFD", dfdOffset, dfdLength, size);
        return result;
    }
    error = readDfd(bytes + dfdOffset, dfdLength, texture);
    if (!error.empty())
        return result;
    if (texture.payload == Ktx2Payload::Etc1s && scheme != 1) {
        error = "KTX2 ETC1S payload with supercompressionScheme " + std::to_string(scheme) +
                " (ETC1S needs BasisLZ, 1)";
        return result;
    }
    if (texture.payload == Ktx2Payload::Uastc && scheme == 1) {
        error = "KTX2 UASTC payload with supercompressionScheme 1 (BasisLZ is for ETC1S only)";
        return result;
    }
    if (headerOnly)
        return result;

    if (kvdLength != 0) {
        if (!fits(kvdOffset, kvdLength, size)) {
            error = rangeProblem("key/value data", kvdOffset, kvdLength, size);
            return result;
        }
        error = readKeyValues(bytes + kvdOffset, kvdLength, texture);
        if (!error.empty())
            return result;
    }

    if (!fits(kHeaderBytes, uint64_t(levels) * kLevelIndexEntry, size)) {
        error =
            rangeProblem("level index", kHeaderBytes, uint64_t(levels) * kLevelIndexEntry, size);
        return result;
    }
    for (uint32_t level = 0; level < levels; ++level) {
        const uint8_t* entry = bytes + kHeaderBytes + level * kLevelIndexEntry;
        const uint64_t offset = read64(entry);
        const uint64_t length = read64(entry + 8);
        const uint64_t uncompressed = read64(entry + 16);
        const std::string name = "level " + std::to_string(level);
        if (!fits(offset, length, size)) {
            error = rangeProblem(name, offset, length, size);
            return result;
        }
        const uint8_t* data = bytes + offset;
        if (texture.payload == Ktx2Payload::Etc1s) {
            texture.levels.emplace_back(data, data + length);
            continue;
        }
        const uint64_t blocks =
            uint64_t((texture.levelWidth(level) + 3) / 4) * ((texture.levelHeight(level) + 3) / 4);
        const uint64_t expected = blocks * kUastcBlockBytes * texture.imagesPerLevel();
        if (texture.supercompression == Ktx2Supercompression::None) {
            if (length != expected) {
                error = "KTX2 " + name + " byteLength " + std::to_string(length) + " is not the " +
                        std::to_string(expected) + " bytes of its UASTC blocks";
                return result;
            }
            texture.levels.emplace_back(data, data + length);
            continue;
        }
        if (uncompressed != expected) {
            error = "KTX2 " + name + " uncompressedByteLength " + std::to_string(uncompressed) +
                    " is not the " + std::to_string(expected) + " bytes of its UASTC blocks";
            return result;
        }
        const unsigned long long frameSize = ZSTD_getFrameContentSize(data, length);
        if (frameSize != expected) {
            error = "KTX2 " + name + " Zstandard frame " +
                    (frameSize == ZSTD_CONTENTSIZE_ERROR ? std::string("is not valid")
                     : frameSize == ZSTD_CONTENTSIZE_UNKNOWN
                         ? std::string("has no content size")
                         : "holds " + std::to_string(frameSize) + " bytes") +
                    ", not the " + std::to_string(expected) + " bytes of its UASTC blocks";
            return result;
        }
        std::vector<uint8_t> inflated(expected);
        const size_t got = ZSTD_decompress(inflated.data(), inflated.size(), data, length);
        if (ZSTD_isError(got) || got != expected) {
            error = "KTX2 " + name + " Zstandard data: " +
                    (ZSTD_isError(got)
                         ? std::string(ZSTD_getErrorName(got))
                         : std::to_string(got) + " bytes instead of " + std::to_string(expected));
            return result;
        }
        texture.levels.push_back(std::move(inflated));
    }

    if (texture.payload == Ktx2Payload::Etc1s) {
        if (!fits(sgdOffset, sgdLength, size)) {
            error = rangeProblem("BasisLZ global data", sgdOffset, sgdLength, size);
            return result;
        }
        error = readBasisLzGlobals(bytes + sgdOffset, size_t(sgdLength),
                                   levels * texture.imagesPerLevel(), texture.basisLz);
        if (!error.empty())
            return result;
        for (size_t i = 0; i < texture.basisLz.images.size(); ++i) {
            const Etc1sImageDesc& image = texture.basisLz.images[i];
            const size_t levelSize = texture.levels[i / texture.imagesPerLevel()].size();
            const std::string name = "BasisLZ image " + std::to_string(i);
            if (!fits(image.rgbSliceOffset, image.rgbSliceLength, levelSize)) {
                error = rangeProblem(name + " RGB slice", image.rgbSliceOffset,
                                     image.rgbSliceLength, levelSize);
                return result;
            }
            if (texture.hasAlpha &&
                (image.alphaSliceLength == 0 ||
                 !fits(image.alphaSliceOffset, image.alphaSliceLength, levelSize))) {
                error = rangeProblem(name + " alpha slice", image.alphaSliceOffset,
                                     image.alphaSliceLength, levelSize);
                return result;
            }
        }
    }
    return result;
}

} // namespace penumbra
