// EXT_texture_webp and EXT_texture_avif: WebP and AVIF images decode to the pixels that were
// encoded (straight alpha, the colour under a transparent pixel kept), the format is told by
// the bytes, the pixel limit is checked before decoding, and textures pick the extension's
// image, fall back on their own source with a warning when it does not decode, and refuse
// the file when the extension is required. The files and how they were made:
// tests/data/image_formats/README.md.

#include "scenegraph/GltfLoader.h"
#include "scenegraph/ImageDecoder.h"
#include "scenegraph/ImageFormat.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

const fs::path kFolder = fs::path(PENUMBRA_TEST_DATA_DIR) / "image_formats";
constexpr size_t kNoLimit = size_t(1) << 28;

// The pixels make.js encoded into rgba.webp and rgba.avif (4x2, rows top to bottom).
const std::vector<uint8_t> kRgba = {
    255, 0,   0,  255, 0,  255, 0,  255, 0,   0,   255, 255, 255, 255, 255, 255, // opaque
    200, 100, 50, 128, 10, 20,  30, 0,   128, 128, 128, 255, 0,   0,   0,   255, // alpha
};
// fallback.png (2x1).
const std::vector<uint8_t> kFallback = {10, 200, 30, 255, 40, 50, 60, 255};

std::vector<uint8_t> readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

DecodedImage decodeFile(const char* name, size_t maxPixels = kNoLimit, bool headerOnly = false) {
    const std::vector<uint8_t> bytes = readBytes(kFolder / name);
    REQUIRE(!bytes.empty());
    return decodeImage(bytes.data(), bytes.size(), maxPixels, headerOnly);
}

// Replaces the first `count` occurrences of `from` in `bytes` by `to` (same length).
void patch(std::vector<uint8_t>& bytes, const std::string& from, const std::string& to,
           int count = 1) {
    auto at = bytes.begin();
    for (int i = 0; i < count; ++i) {
        at = std::search(at, bytes.end(), from.begin(), from.end());
        REQUIRE(at != bytes.end());
        at = std::copy(to.begin(), to.end(), at);
    }
    CHECK(std::search(at, bytes.end(), from.begin(), from.end()) == bytes.end());
}

std::optional<Scene> loadFromText(const std::string& json, const std::string& name,
                                  LoadReport& report) {
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(json.data()),
                                         json.size());
    return loadGltfFromMemory(bytes, kFolder, name, report);
}

nlohmann::json readJson(const char* name) {
    const std::vector<uint8_t> bytes = readBytes(kFolder / name);
    return nlohmann::json::parse(bytes.begin(), bytes.end());
}

} // namespace

TEST_CASE("lossless WebP and AVIF decode to the encoded pixels, alpha straight") {
    for (const char* name : {"rgba.webp", "rgba.avif"}) {
        CAPTURE(name);
        const DecodedImage image = decodeFile(name);
        REQUIRE_MESSAGE(image.error.empty(), image.error);
        CHECK(image.width == 4);
        CHECK(image.height == 2);
        // (200, 100, 50) at alpha 128 and (10, 20, 30) at alpha 0 would read (100, 50, 25) and
        // (0, 0, 0) premultiplied, which OpenImageIO 2.4's WebP reader returns.
        CHECK(image.rgba == kRgba);
    }
}

TEST_CASE("a premultiplied-alpha AVIF decodes to straight alpha") {
    // Stored (100, 50, 25, 128) and (64, 64, 64, 64) with the file's premultiplied flag set:
    // 100 * 255 / 128 = 199.2, 50 * 255 / 128 = 99.6, 25 * 255 / 128 = 49.8, 64 * 255 / 64 = 255.
    const DecodedImage image = decodeFile("premultiplied.avif");
    REQUIRE_MESSAGE(image.error.empty(), image.error);
    REQUIRE(image.width == 2);
    REQUIRE(image.height == 1);
    CHECK(image.rgba == std::vector<uint8_t>{199, 100, 50, 128, 255, 255, 255, 64});
}

TEST_CASE("the image format is told by the bytes") {
    const auto format = [](const std::vector<uint8_t>& b) {
        return detectImageFormat(b.data(), b.size());
    };
    CHECK(format(readBytes(kFolder / "fallback.png")) == ImageFormat::Png);
    CHECK(format(readBytes(kFolder / "rgba.webp")) == ImageFormat::WebP);
    CHECK(format(readBytes(kFolder / "rgba.avif")) == ImageFormat::Avif);
    CHECK(format({0xFF, 0xD8, 0xFF, 0xE0}) == ImageFormat::Jpeg);

    std::vector<uint8_t> riff = readBytes(kFolder / "rgba.webp");
    patch(riff, "WEBP", "WAVE");
    CHECK(format(riff) == ImageFormat::Unknown);

    // An HEIF whose items are HEVC, not AV1 (mif1 names any codec; avif and miaf are patched
    // away so that mif1 is what is left).
    std::vector<uint8_t> heic = readBytes(kFolder / "rgba.avif");
    patch(heic, "av01", "hvc1", 2); // the colour item and its alpha item
    CHECK(format(heic) == ImageFormat::Unknown);
    std::vector<uint8_t> mif1Only = readBytes(kFolder / "rgba.avif");
    patch(mif1Only, "avif", "heic", 2); // the major brand and a compatible one
    CHECK(format(mif1Only) == ImageFormat::Avif);

    // Cut anywhere, the box walk stays inside the bytes and finds no AVIF.
    const std::vector<uint8_t> avif = readBytes(kFolder / "rgba.avif");
    for (size_t size : {size_t(0), size_t(7), size_t(12), size_t(28), size_t(40), size_t(100)})
        CHECK(detectImageFormat(avif.data(), size) == ImageFormat::Unknown);

    const DecodedImage unknown = decodeImage(riff.data(), riff.size(), kNoLimit, false);
    CHECK(unknown.error == "not a PNG, JPEG, WebP, AVIF or KTX2 image (glTF 2.0 allows PNG and "
                           "JPEG, EXT_texture_webp, EXT_texture_avif and KHR_texture_basisu add "
                           "the others)");
}

TEST_CASE("WebP and AVIF sizes are checked against the pixel limit before decoding") {
    for (const char* name : {"rgba.webp", "rgba.avif", "corrupt.webp", "corrupt.avif"}) {
        CAPTURE(name);
        // The corrupt files' headers read: the limit refuses them before their data is seen.
        const DecodedImage refused = decodeFile(name, 7);
        CHECK(refused.error == "4x2 pixels exceeds the limit of 7 pixels");
        CHECK(refused.rgba.empty());
        const DecodedImage header = decodeFile(name, 8, true);
        CHECK_MESSAGE(header.error.empty(), header.error);
        CHECK(header.width == 4);
        CHECK(header.height == 2);
        CHECK(header.rgba.empty());
    }
    CHECK(decodeFile("corrupt.webp").error == "cannot decode: WebP data: bitstream error");
    CHECK(decodeFile("corrupt.avif").error ==
          "cannot decode: AVIF data: Invalid input: Unspecified: AV1 stream was rejected because "
          "an OBU size is truncated");
}

TEST_CASE("EXT_texture_webp and EXT_texture_avif are supported") {
    const auto& list = supportedExtensions();
    CHECK(std::find(list.begin(), list.end(), "EXT_texture_webp") != list.end());
    CHECK(std::find(list.begin(), list.end(), "EXT_texture_avif") != list.end());
}

TEST_CASE("a required WebP or AVIF texture uses its image (file, GLB bufferView, data URI)") {
    for (const char* name :
         {"webp_required.gltf", "webp_required.glb", "webp_data_uri.gltf", "avif_required.gltf"}) {
        CAPTURE(name);
        LoadReport report;
        const auto scene = loadGltf(kFolder / name, report);
        REQUIRE_MESSAGE(scene, report.error);
        CHECK(report.warnings.empty());
        REQUIRE(scene->textures.size() == 1);
        CHECK(scene->textures[0].image == ImageId{0u});
        REQUIRE(scene->images.size() == 1);
        CHECK(scene->images[0].width == 4);
        CHECK(scene->images[0].height == 2);
        CHECK(scene->images[0].pixels == kRgba);
        CHECK(scene->images[0].colorSpace == ColorSpace::Srgb); // a base colour texture
    }
}

TEST_CASE("an optional WebP or AVIF image that decodes is used instead of the PNG source") {
    for (const char* name : {"webp_optional.gltf", "avif_optional.gltf"}) {
        CAPTURE(name);
        LoadReport report;
        const auto scene = loadGltf(kFolder / name, report);
        REQUIRE_MESSAGE(scene, report.error);
        CHECK(report.warnings.empty());
        REQUIRE(scene->textures.size() == 1);
        CHECK(scene->textures[0].image == ImageId{1u});
        REQUIRE(scene->images.size() == 2);
        CHECK(scene->images[1].pixels == kRgba);
        CHECK(scene->images[0].pixels == kFallback); // decoded too, unused
    }
}

TEST_CASE("an optional WebP or AVIF image that does not decode falls back on the source") {
    struct Case {
        const char* file;
        const char* warning;
    };
    for (const Case& c : {
             Case{"webp_corrupt_optional.gltf",
                  "webp_corrupt_optional.gltf: texture 0: EXT_texture_webp image 1 "
                  "(corrupt.webp): cannot decode: WebP data: bitstream error; using its source "
                  "image 0 instead"},
             Case{"avif_corrupt_optional.gltf",
                  "avif_corrupt_optional.gltf: texture 0: EXT_texture_avif image 1 "
                  "(corrupt.avif): cannot decode: AVIF data: Invalid input: Unspecified: AV1 "
                  "stream was rejected because an OBU size is truncated; using its source image "
                  "0 instead"},
         }) {
        CAPTURE(c.file);
        LoadReport report;
        const auto scene = loadGltf(kFolder / c.file, report);
        REQUIRE_MESSAGE(scene, report.error);
        // One warning: the image's own ("...; drawn without it") is left out, since the texture
        // warning says what is drawn instead.
        REQUIRE(report.warnings.size() == 1);
        CHECK(report.warnings[0] == c.warning);
        REQUIRE(scene->textures.size() == 1);
        CHECK(scene->textures[0].image == ImageId{0u});
        CHECK(scene->images[0].pixels == kFallback);
        CHECK_FALSE(scene->images[1].decoded());
    }
}

TEST_CASE("a required WebP or AVIF image that does not decode refuses the file") {
    struct Case {
        const char* file;
        const char* reason;
    };
    for (const Case& c : {
             Case{"webp_corrupt_required.gltf",
                  "texture 0: EXT_texture_webp image 0 (corrupt.webp): cannot decode: WebP data: "
                  "bitstream error; the file requires EXT_texture_webp, so the texture has no "
                  "fallback"},
             Case{"avif_corrupt_required.gltf",
                  "texture 0: EXT_texture_avif image 0 (corrupt.avif): cannot decode: AVIF data: "
                  "Invalid input: Unspecified: AV1 stream was rejected because an OBU size is "
                  "truncated; the file requires EXT_texture_avif, so the texture has no "
                  "fallback"},
         }) {
        CAPTURE(c.file);
        LoadReport report;
        CHECK_FALSE(loadGltf(kFolder / c.file, report));
        CHECK(report.error == (kFolder / c.file).string() + ": " + c.reason);
    }
}

TEST_CASE("an optional extension image with nothing to fall back on leaves the texture empty") {
    nlohmann::json doc = readJson("webp_corrupt_optional.gltf");
    doc["textures"][0].erase("source");
    LoadReport report;
    const auto scene = loadFromText(doc.dump(), "no_source.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    REQUIRE(report.warnings.size() == 1);
    CHECK(report.warnings[0] ==
          "no_source.gltf: texture 0: EXT_texture_webp image 1 (corrupt.webp): cannot decode: "
          "WebP data: bitstream error; it has no other image and is drawn without one");
    CHECK_FALSE(scene->textures[0].image.valid());
}

TEST_CASE("the extensions' source indices are checked like the texture's own") {
    nlohmann::json doc = readJson("webp_required.gltf");
    doc["textures"][0]["extensions"]["EXT_texture_webp"]["source"] = 3;
    LoadReport report;
    CHECK_FALSE(loadFromText(doc.dump(), "bad_source.gltf", report));
    CHECK(report.error ==
          "bad_source.gltf: texture 0 EXT_texture_webp: source image 3 does not exist (1 images)");
}
