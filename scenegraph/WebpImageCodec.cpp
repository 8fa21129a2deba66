#include "ImageCodecs.h"

#include <webp/decode.h>

namespace penumbra {
namespace {

std::string statusText(VP8StatusCode status) {
    switch (status) {
    case VP8_STATUS_OUT_OF_MEMORY:
        return "out of memory";
    case VP8_STATUS_INVALID_PARAM:
        return "invalid parameter";
    case VP8_STATUS_BITSTREAM_ERROR:
        return "bitstream error";
    case VP8_STATUS_UNSUPPORTED_FEATURE:
        return "unsupported feature";
    case VP8_STATUS_NOT_ENOUGH_DATA:
        return "the data ends early";
    default:
        return "status " + std::to_string(int(status));
    }
}

} // namespace

DecodedImage decodeWebp(const uint8_t* bytes, size_t size, size_t maxPixels, bool headerOnly) {
    DecodedImage out;
    WebPDecoderConfig config;
    if (!WebPInitDecoderConfig(&config)) {
        out.error = "cannot decode: libwebp's decoder version does not match its header";
        return out;
    }
    if (const VP8StatusCode status = WebPGetFeatures(bytes, size, &config.input);
        status != VP8_STATUS_OK) {
        out.error = "cannot decode: WebP header: " + statusText(status);
        return out;
    }
    const WebPBitstreamFeatures& features = config.input;
    if (features.has_animation) {
        out.error = "is an animated WebP, which is not supported";
        return out;
    }
    out.error = pixelLimitProblem(features.width, features.height, maxPixels);
    if (!out.error.empty())
        return out;
    if (headerOnly) {
        out.width = features.width;
        out.height = features.height;
        return out;
    }

    // libwebp writes straight (unassociated) RGBA into our buffer; an image without alpha
    // comes out opaque.
    std::vector<uint8_t> rgba(size_t(features.width) * size_t(features.height) * 4);
    config.output.colorspace = MODE_RGBA;
    config.output.is_external_memory = 1;
    config.output.u.RGBA.rgba = rgba.data();
    config.output.u.RGBA.stride = features.width * 4;
    config.output.u.RGBA.size = rgba.size();
    const VP8StatusCode status = WebPDecode(bytes, size, &config);
    WebPFreeDecBuffer(&config.output); // frees nothing of ours: the memory is external
    if (status != VP8_STATUS_OK) {
        out.error = "cannot decode: WebP data: " + statusText(status);
        return out;
    }
    out.width = features.width;
    out.height = features.height;
    out.rgba = std::move(rgba);
    return out;
}

} // namespace penumbra
