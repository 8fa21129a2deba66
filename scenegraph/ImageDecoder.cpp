#include "ImageDecoder.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <memory>

namespace penumbra {
namespace {

// OpenImageIO picks its reader from the name's extension; glTF images are PNG or JPEG, so the
// magic bytes name the format instead of the URI (GLB images have no name at all).
const char* nameForMagic(const uint8_t* bytes, size_t size) {
    static const uint8_t png[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (size >= sizeof(png) && std::memcmp(bytes, png, sizeof(png)) == 0)
        return "image.png";
    if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF)
        return "image.jpg";
    return nullptr;
}

} // namespace

DecodedImage decodeImage(const uint8_t* bytes, size_t size, size_t maxPixels, bool headerOnly) {
    DecodedImage out;
    const char* name = nameForMagic(bytes, size);
    if (!name) {
        out.error = "not a PNG or JPEG image (glTF 2.0 allows only these)";
        return out;
    }
    // IOMemReader takes a non-const pointer but only reads through it.
    OIIO::Filesystem::IOMemReader reader(const_cast<uint8_t*>(bytes), size);
    OIIO::Filesystem::IOProxy* proxy = &reader;
    OIIO::ImageSpec config;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);
    config.attribute("oiio:UnassociatedAlpha", 1); // keep alpha straight, as glTF stores it
    auto input = OIIO::ImageInput::open(name, &config);
    if (!input) {
        out.error = "cannot decode: " + OIIO::geterror();
        return out;
    }
    const OIIO::ImageSpec spec = input->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) {
        out.error = "has no pixels";
        return out;
    }
    const size_t pixels = size_t(spec.width) * size_t(spec.height);
    if (pixels > maxPixels) {
        out.error = std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                    " pixels exceeds the limit of " + std::to_string(maxPixels) + " pixels";
        return out;
    }
    out.width = spec.width;
    out.height = spec.height;
    if (headerOnly)
        return out;

    const int channels = std::min(spec.nchannels, 4);
    std::vector<uint8_t> raw(pixels * size_t(channels));
    if (!input->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, raw.data())) {
        out.error = "cannot decode: " + input->geterror();
        out.width = out.height = 0;
        return out;
    }
    out.rgba.resize(pixels * 4);
    for (size_t p = 0; p < pixels; ++p) {
        const uint8_t* src = &raw[p * size_t(channels)];
        uint8_t* dst = &out.rgba[p * 4];
        switch (channels) {
        case 1:
            dst[0] = dst[1] = dst[2] = src[0];
            dst[3] = 255;
            break;
        case 2:
            dst[0] = dst[1] = dst[2] = src[0];
            dst[3] = src[1];
            break;
        case 3:
            dst[0] = src[0], dst[1] = src[1], dst[2] = src[2];
            dst[3] = 255;
            break;
        default:
            std::memcpy(dst, src, 4);
        }
    }
    return out;
}

} // namespace penumbra
