#include "ImageCodecs.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstring>

namespace penumbra {

DecodedImage decodeWithOiio(const char* name, const uint8_t* bytes, size_t size, size_t maxPixels,
                            bool headerOnly) {
    DecodedImage out;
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
    out.error = pixelLimitProblem(spec.width, spec.height, maxPixels);
    if (!out.error.empty())
        return out;
    out.width = spec.width;
    out.height = spec.height;
    if (headerOnly)
        return out;

    const size_t pixels = size_t(spec.width) * size_t(spec.height);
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
