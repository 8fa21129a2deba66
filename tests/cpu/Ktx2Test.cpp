// KHR_texture_basisu without the encoder: the committed KTX2 files of tests/data/ktx2 decode,
// every level (and every layer of the array), to the pixels basisu -unpack gave for them
// (README.md there); the texture path picks the KTX2 image and falls back on the source; and
// hostile files (cut short, offsets out of the file, huge sizes, a bad DFD, bad Huffman tables,
// a reserved block mode, any byte flipped) give a clear error, never a crash or a read outside
// the buffer. Ktx2ConformanceTest.cpp compares many more files with the encoder itself.

#include "scenegraph/GltfLoader.h"
#include "scenegraph/ImageDecoder.h"
#include "scenegraph/Ktx2Container.h"
#include "scenegraph/Ktx2Decoder.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

const fs::path kData = fs::path(PENUMBRA_TEST_DATA_DIR);
const fs::path kFolder = kData / "ktx2";
constexpr size_t kNoLimit = size_t(1) << 28;

std::vector<uint8_t> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

DecodedImage readPng(const fs::path& path) {
    const std::vector<uint8_t> bytes = readBytes(path);
    REQUIRE_MESSAGE(!bytes.empty(), path.string());
    DecodedImage image = decodeImage(bytes.data(), bytes.size(), kNoLimit, false);
    REQUIRE_MESSAGE(image.error.empty(), image.error);
    return image;
}

void put32(std::vector<uint8_t>& bytes, size_t at, uint32_t value) {
    for (int i = 0; i < 4; ++i)
        bytes[at + size_t(i)] = uint8_t(value >> (8 * i));
}
void put64(std::vector<uint8_t>& bytes, size_t at, uint64_t value) {
    put32(bytes, at, uint32_t(value));
    put32(bytes, at + 4, uint32_t(value >> 32));
}
uint32_t get32(const std::vector<uint8_t>& bytes, size_t at) {
    return uint32_t(bytes[at]) | uint32_t(bytes[at + 1]) << 8 | uint32_t(bytes[at + 2]) << 16 |
           uint32_t(bytes[at + 3]) << 24;
}

// readKtx2 then every level's decode: the first error, or "".
std::string decodeAll(const std::vector<uint8_t>& bytes) {
    const Ktx2ReadResult read = readKtx2(bytes.data(), bytes.size(), kNoLimit);
    if (!read.error.empty())
        return read.error;
    for (uint32_t level = 0; level < read.texture.levels.size(); ++level) {
        std::vector<Ktx2Image> images;
        const std::string problem = decodeKtx2Level(read.texture, level, images);
        if (!problem.empty())
            return problem;
    }
    return {};
}

struct Committed {
    const char* file;
    uint32_t levels;
    uint32_t layers;
    Ktx2Payload payload;
    Ktx2Supercompression supercompression;
    bool alpha;
};

constexpr Committed kCommitted[] = {
    {"etc1s-rgba-64x64", 7, 1, Ktx2Payload::Etc1s, Ktx2Supercompression::BasisLz, true},
    {"uastc-rgb-37x21-zstd", 6, 1, Ktx2Payload::Uastc, Ktx2Supercompression::Zstandard, false},
    {"uastc-rgba-array-20x12", 5, 3, Ktx2Payload::Uastc, Ktx2Supercompression::None, true},
};

} // namespace

TEST_CASE("the committed KTX2 files decode to basisu's pixels, every level and layer") {
    for (const Committed& c : kCommitted) {
        CAPTURE(c.file);
        const std::vector<uint8_t> bytes = readBytes(kFolder / (std::string(c.file) + ".ktx2"));
        const Ktx2ReadResult read = readKtx2(bytes.data(), bytes.size(), kNoLimit);
        REQUIRE_MESSAGE(read.error.empty(), read.error);
        const Ktx2Texture& t = read.texture;
        CHECK(t.levels.size() == c.levels);
        CHECK(t.layers == c.layers);
        CHECK(t.faces == 1);
        CHECK(t.payload == c.payload);
        CHECK(t.supercompression == c.supercompression);
        CHECK(t.hasAlpha == c.alpha);
        CHECK(t.srgb); // basisu's default
        CHECK(std::find(t.keyValues.begin(), t.keyValues.end(),
                        std::pair<std::string, std::string>(
                            "KTXwriter", std::string("Basis Universal 1.15\0", 21))) !=
              t.keyValues.end());
        for (uint32_t level = 0; level < t.levels.size(); ++level) {
            std::vector<Ktx2Image> images;
            const std::string problem = decodeKtx2Level(t, level, images);
            REQUIRE_MESSAGE(problem.empty(), problem);
            REQUIRE(images.size() == c.layers);
            for (uint32_t layer = 0; layer < images.size(); ++layer) {
                // The array's expected pixels are committed for level 0 only.
                if (c.layers > 1 && level > 0)
                    continue;
                CAPTURE(level);
                CAPTURE(layer);
                const std::string suffix = c.layers > 1 ? ".layer" + std::to_string(layer)
                                                        : ".level" + std::to_string(level);
                const DecodedImage expected =
                    readPng(kFolder / (std::string(c.file) + suffix + ".png"));
                CHECK(uint32_t(expected.width) == images[layer].width);
                CHECK(uint32_t(expected.height) == images[layer].height);
                CHECK(expected.rgba == images[layer].rgba);
            }
        }
    }
}

TEST_CASE("a KTX2 image decodes through decodeImage: the first layer's level 0") {
    const std::vector<uint8_t> bytes = readBytes(kFolder / "uastc-rgba-array-20x12.ktx2");
    const DecodedImage image = decodeImage(bytes.data(), bytes.size(), kNoLimit, false);
    REQUIRE_MESSAGE(image.error.empty(), image.error);
    CHECK(image.width == 20);
    CHECK(image.height == 12);
    CHECK(image.rgba == readPng(kFolder / "uastc-rgba-array-20x12.layer0.png").rgba);
    CHECK(image.mipLevels.size() == 4); // 10x6, 5x3, 2x1, 1x1 of layer 0
    CHECK(image.mipLevels[0].size() == 10 * 6 * 4);

    const DecodedImage header = decodeImage(bytes.data(), bytes.size(), kNoLimit, true);
    CHECK(header.error.empty());
    CHECK(header.width == 20);
    CHECK(header.height == 12);
    CHECK(header.rgba.empty());

    // The limit counts every layer: 20 x 12 x 3 = 720 texels.
    CHECK(decodeImage(bytes.data(), bytes.size(), 720, true).error.empty());
    CHECK(decodeImage(bytes.data(), bytes.size(), 719, true).error ==
          "cannot decode: KTX2 20x12 x 3 layers x 1 faces = 720 pixels exceeds the limit of 719 "
          "pixels");
}

TEST_CASE("KHR_texture_basisu is supported and its image is used, with the source as fallback") {
    const auto& list = supportedExtensions();
    CHECK(std::find(list.begin(), list.end(), "KHR_texture_basisu") != list.end());

    {
        LoadReport report;
        const auto scene = loadGltf(kFolder / "basisu_required.gltf", report);
        REQUIRE_MESSAGE(scene, report.error);
        CHECK(report.warnings.empty());
        REQUIRE(scene->textures.size() == 1);
        CHECK(scene->textures[0].image == ImageId{0u});
        CHECK(scene->images[0].width == 64);
        CHECK(scene->images[0].pixels == readPng(kFolder / "etc1s-rgba-64x64.level0.png").rgba);
        // The file's whole chain comes along for the renderer to upload: levels 1-6, 32x32
        // down to 1x1.
        REQUIRE(scene->images[0].mipLevels.size() == 6);
        for (size_t level = 1; level <= 6; ++level) {
            CAPTURE(level);
            CHECK(scene->images[0].mipLevels[level - 1] ==
                  readPng(kFolder / ("etc1s-rgba-64x64.level" + std::to_string(level) + ".png"))
                      .rgba);
        }
    }
    {
        LoadReport report;
        const auto scene = loadGltf(kFolder / "basisu_optional.gltf", report);
        REQUIRE_MESSAGE(scene, report.error);
        CHECK(report.warnings.empty());
        CHECK(scene->textures[0].image == ImageId{1u});
        CHECK(scene->images[1].pixels == readPng(kFolder / "uastc-rgb-37x21-zstd.level0.png").rgba);
        CHECK(scene->images[1].mipLevels.size() == 5); // 18x10 down to 1x1
        CHECK(scene->images[1].mipLevels.back() ==
              readPng(kFolder / "uastc-rgb-37x21-zstd.level5.png").rgba);
        CHECK(scene->images[0].mipLevels.empty()); // a PNG: the renderer makes its chain
    }
    {
        LoadReport report;
        const auto scene = loadGltf(kFolder / "basisu_corrupt_optional.gltf", report);
        REQUIRE_MESSAGE(scene, report.error);
        REQUIRE(report.warnings.size() == 1);
        CHECK(report.warnings[0] ==
              "basisu_corrupt_optional.gltf: texture 0: KHR_texture_basisu image 1 "
              "(corrupt.ktx2): cannot decode: KTX2 DFD (offset 224, length 44) runs past the 200 "
              "bytes it lies in; using its source image 0 instead");
        CHECK(scene->textures[0].image == ImageId{0u});
        CHECK(scene->images[0].pixels == readPng(kFolder / "fallback.png").rgba);
    }
    {
        LoadReport report;
        const fs::path path = kData / "bad" / "ktx2_corrupt_required.gltf";
        CHECK_FALSE(loadGltf(path, report));
        CHECK(report.error == path.string() +
                                  ": texture 0: KHR_texture_basisu image 0 (ktx2_truncated.ktx2): "
                                  "cannot decode: KTX2 DFD (offset 224, length 44) runs past "
                                  "the 200 bytes it lies in; the file requires "
                                  "KHR_texture_basisu, so the texture has no fallback");
    }
}

TEST_CASE("hostile KTX2 headers give clear errors") {
    const std::vector<uint8_t> etc1s = readBytes(kFolder / "etc1s-rgba-64x64.ktx2");
    const std::vector<uint8_t> uastc = readBytes(kFolder / "uastc-rgba-array-20x12.ktx2");
    struct Case {
        const char* what;
        std::vector<uint8_t> bytes;
        std::string error;
    };
    std::vector<Case> cases;
    const auto patched = [&](const std::vector<uint8_t>& base, auto change) {
        std::vector<uint8_t> b = base;
        change(b);
        return b;
    };
    cases.push_back({"not KTX2", std::vector<uint8_t>(etc1s.begin() + 1, etc1s.end()),
                     "KTX2 identifier missing (not a KTX 2.0 file)"});
    cases.push_back({"header cut", std::vector<uint8_t>(etc1s.begin(), etc1s.begin() + 79),
                     "KTX2 header needs 80 bytes, the file has 79"});
    cases.push_back({"vkFormat", patched(etc1s, [](auto& b) { put32(b, 12, 43); }),
                     "KTX2 vkFormat 43 is not VK_FORMAT_UNDEFINED (0), which a Basis Universal "
                     "payload needs"});
    cases.push_back({"huge",
                     patched(etc1s,
                             [](auto& b) {
                                 put32(b, 20, 65536);
                                 put32(b, 24, 65536);
                             }),
                     "KTX2 65536x65536 x 1 layers x 1 faces = 4294967296 pixels exceeds the limit "
                     "of 268435456 pixels"});
    cases.push_back({"3D", patched(etc1s, [](auto& b) { put32(b, 28, 4); }),
                     "KTX2 pixelDepth 4 makes a 3D texture, which KHR_texture_basisu does not "
                     "allow"});
    cases.push_back({"widest", patched(etc1s, [](auto& b) { put32(b, 20, 0x80000000u); }),
                     // (counting its 32 levels once looped for ever: a shift by 32)
                     "KTX2 2147483648x64 x 1 layers x 1 faces = 137438953472 pixels exceeds the "
                     "limit of 268435456 pixels"});
    cases.push_back({"faces", patched(etc1s, [](auto& b) { put32(b, 36, 5); }),
                     "KTX2 faceCount 5 is neither 1 nor 6"});
    cases.push_back({"levels", patched(etc1s, [](auto& b) { put32(b, 40, 30); }),
                     "KTX2 levelCount 30 exceeds the 7 levels a 64x64 texture has"});
    cases.push_back({"scheme", patched(etc1s, [](auto& b) { put32(b, 44, 3); }),
                     "KTX2 supercompressionScheme 3 is not none (0), BasisLZ (1) or Zstandard "
                     "(2)"});
    cases.push_back({"UASTC as BasisLZ", patched(uastc, [](auto& b) { put32(b, 44, 1); }),
                     "KTX2 UASTC payload with supercompressionScheme 1 (BasisLZ is for ETC1S "
                     "only)"});
    cases.push_back({"DFD offset", patched(etc1s, [](auto& b) { put32(b, 48, 0xFFFFFFF0u); }),
                     "KTX2 DFD (offset 4294967280, length 60) runs past the " +
                         std::to_string(etc1s.size()) + " bytes it lies in"});
    const size_t dfd = get32(etc1s, 48);
    cases.push_back({"DFD model", patched(etc1s, [&](auto& b) { b[dfd + 12] = 99; }),
                     "KTX2 DFD colorModel 99 is neither ETC1S (163) nor UASTC (166), the payloads "
                     "of KHR_texture_basisu"});
    cases.push_back({"DFD size", patched(etc1s, [&](auto& b) { put32(b, dfd, 12); }),
                     "KTX2 DFD dfdTotalSize 12 differs from dfdByteLength 60"});
    cases.push_back({"level offset", patched(etc1s, [](auto& b) { put64(b, 80, ~uint64_t(0)); }),
                     "KTX2 level 0 (offset 18446744073709551615, length " +
                         std::to_string(get32(etc1s, 88)) + ") runs past the " +
                         std::to_string(etc1s.size()) + " bytes it lies in"});
    cases.push_back({"UASTC level length", patched(uastc, [](auto& b) { put64(b, 88, 16); }),
                     "KTX2 level 0 byteLength 16 is not the 720 bytes of its UASTC blocks"});
    const size_t sgd = get32(etc1s, 64);
    cases.push_back(
        {"BasisLZ lengths", patched(etc1s, [&](auto& b) { put32(b, sgd + 4, 1); }),
         "KTX2 BasisLZ global data is " + std::to_string(get32(etc1s, 72)) +
             " bytes but its 7 image descriptions and lengths (endpoints 1, "
             "selectors " +
             std::to_string(get32(etc1s, sgd + 8)) + ", tables " +
             std::to_string(get32(etc1s, sgd + 12)) + ", extended 0) make " +
             std::to_string(20 + 7 * 20 + 1 + get32(etc1s, sgd + 8) + get32(etc1s, sgd + 12))});
    cases.push_back({"BasisLZ slice",
                     patched(etc1s, [&](auto& b) { put32(b, sgd + 20 + 4, 5000); }),
                     "KTX2 BasisLZ image 0 RGB slice (offset 5000, length " +
                         std::to_string(get32(etc1s, sgd + 20 + 8)) + ") runs past the " +
                         std::to_string(get32(etc1s, 88)) + " bytes it lies in"});
    for (const Case& c : cases) {
        CAPTURE(c.what);
        const Ktx2ReadResult read = readKtx2(c.bytes.data(), c.bytes.size(), kNoLimit);
        CHECK(read.error == c.error);
    }
}

TEST_CASE("hostile KTX2 payloads give clear errors") {
    const std::vector<uint8_t> etc1s = readBytes(kFolder / "etc1s-rgba-64x64.ktx2");
    const size_t sgd = get32(etc1s, 64);
    const size_t tables = sgd + 20 + 7 * 20 + get32(etc1s, sgd + 4) + get32(etc1s, sgd + 8);
    {
        // Slice tables whose first Huffman table declares 21 code-length codes of 7 bits each,
        // all the same length: over-subscribed.
        std::vector<uint8_t> b = etc1s;
        std::fill(b.begin() + long(tables), b.begin() + long(tables + get32(etc1s, sgd + 12)),
                  0xFF);
        CHECK(decodeAll(b) == "KTX2 level 0: BasisLZ slice tables Huffman table has 31 "
                              "code-length codes (at most 21)");
        std::fill(b.begin() + long(tables), b.begin() + long(tables + get32(etc1s, sgd + 12)),
                  0x00);
        CHECK(decodeAll(b) ==
              "KTX2 level 0: BasisLZ RGB slice holds a code its Huffman table lacks");
    }
    {
        // An endpoint codebook cut to one byte.
        std::vector<uint8_t> b = etc1s;
        std::fill(b.begin() + long(sgd + 20 + 7 * 20 + 1),
                  b.begin() + long(sgd + 20 + 7 * 20 + get32(etc1s, sgd + 4)), 0x00);
        CHECK(decodeAll(b).find("KTX2 level 0: BasisLZ endpoint codebook") == 0);
    }
    {
        // UASTC's reserved mode code 69 in the first block.
        std::vector<uint8_t> b = readBytes(kFolder / "uastc-rgba-array-20x12.ktx2");
        const size_t level0 = get32(b, 80);
        b[level0] = 69;
        CHECK(decodeAll(b) ==
              "KTX2 level 0 image 0 block (0, 0): UASTC block uses the reserved mode code 69");
    }
    {
        // A corrupt Zstandard frame.
        std::vector<uint8_t> b = readBytes(kFolder / "uastc-rgb-37x21-zstd.ktx2");
        const size_t level0 = get32(b, 80);
        std::fill(b.begin() + long(level0) + 8, b.begin() + long(level0 + get32(b, 88)), 0xAA);
        const std::string error = decodeAll(b);
        CHECK(error.find("KTX2 level 0 Zstandard data: ") == 0);
    }
}

TEST_CASE("KTX2 files cut anywhere or with any byte flipped fail cleanly") {
    for (const Committed& c : kCommitted) {
        CAPTURE(c.file);
        const std::vector<uint8_t> bytes = readBytes(kFolder / (std::string(c.file) + ".ktx2"));
        size_t failures = 0;
        for (size_t size = 0; size < bytes.size(); ++size) {
            // A heap copy of exactly `size` bytes, so that AddressSanitizer sees any read past it.
            const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + long(size));
            failures += !decodeAll(cut).empty();
        }
        // Every cut loses the end of the last level (the largest one's data comes last).
        CHECK(failures == bytes.size());
        for (size_t at = 0; at < bytes.size(); ++at) {
            std::vector<uint8_t> flipped = bytes;
            flipped[at] ^= 0xFF;
            (void)decodeAll(flipped); // an error or other pixels; what matters is no crash
        }
    }
}
