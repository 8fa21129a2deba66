#pragma once
// Internal to the loader: the KTX 2.0 container (KTX 2.0 specification, Khronos) as
// KHR_texture_basisu uses it: a Basis Universal payload (UASTC, or ETC1S with its BasisLZ global
// data), supercompression none, BasisLZ or Zstandard, levels, array layers and cube faces. Every
// offset and length is checked against the file before it is used; Zstandard levels are
// inflated here (libzstd) to exactly the size the file states.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace penumbra {

enum class Ktx2Payload { Uastc, Etc1s };

// supercompressionScheme values (KTX 2.0, section 3.1.1).
enum class Ktx2Supercompression : uint32_t { None = 0, BasisLz = 1, Zstandard = 2 };

// One ETC1S image's slices inside its level (BasisLZ global data, ktxBasisLzEtc1sImageDesc).
struct Etc1sImageDesc {
    uint32_t flags = 0;
    uint32_t rgbSliceOffset = 0; // from the start of the image's level
    uint32_t rgbSliceLength = 0;
    uint32_t alphaSliceOffset = 0;
    uint32_t alphaSliceLength = 0;
};

// The BasisLZ global data: the codebooks and Huffman tables all ETC1S slices share.
struct BasisLzGlobals {
    uint32_t endpointCount = 0;
    uint32_t selectorCount = 0;
    std::vector<uint8_t> endpoints;     // the endpoint codebook's bit stream
    std::vector<uint8_t> selectors;     // the selector codebook's bit stream
    std::vector<uint8_t> tables;        // the slices' Huffman tables
    std::vector<Etc1sImageDesc> images; // by level, then layer, then face
};

struct Ktx2Texture {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t layers = 1; // layerCount, 1 for a texture that is not an array
    uint32_t faces = 1;  // 1, or 6 for a cube map
    Ktx2Payload payload = Ktx2Payload::Uastc;
    Ktx2Supercompression supercompression = Ktx2Supercompression::None;
    bool srgb = false;                        // the DFD's transfer function is sRGB
    bool hasAlpha = false;                    // UASTC RGBA/RRRG, or ETC1S with an alpha slice
    std::vector<std::vector<uint8_t>> levels; // level 0 first; Zstandard already inflated
    std::vector<std::pair<std::string, std::string>> keyValues;
    BasisLzGlobals basisLz; // ETC1S only

    [[nodiscard]] uint32_t levelWidth(uint32_t level) const { return std::max(1u, width >> level); }
    [[nodiscard]] uint32_t levelHeight(uint32_t level) const {
        return std::max(1u, height >> level);
    }
    [[nodiscard]] uint32_t imagesPerLevel() const { return layers * faces; }
};

struct Ktx2ReadResult {
    Ktx2Texture texture;
    std::string error; // "KTX2 <field> <value>: why", empty on success
};

// Parses and checks the container; refuses more than maxPixels texels in level 0 (all layers
// and faces together) before any level is copied or inflated. headerOnly stops after the
// header and the DFD (width and height are then known).
[[nodiscard]] Ktx2ReadResult readKtx2(const uint8_t* bytes, size_t size, size_t maxPixels,
                                      bool headerOnly = false);

// Whether the bytes start with the KTX 2.0 identifier.
[[nodiscard]] bool hasKtx2Identifier(const uint8_t* bytes, size_t size);

} // namespace penumbra
