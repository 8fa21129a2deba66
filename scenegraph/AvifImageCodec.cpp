#include "ImageCodecs.h"

#include <libheif/heif.h>

#include <algorithm>
#include <cstring>
#include <memory>

namespace penumbra {
namespace {

// heif_init() once for the program, heif_deinit() at exit: libheif counts the calls.
struct LibheifSession {
    LibheifSession() { heif_init(nullptr); }
    ~LibheifSession() { heif_deinit(); }
};

struct ContextFree {
    void operator()(heif_context* c) const { heif_context_free(c); }
};
struct HandleRelease {
    void operator()(heif_image_handle* h) const { heif_image_handle_release(h); }
};
struct ImageRelease {
    void operator()(heif_image* i) const { heif_image_release(i); }
};
struct OptionsFree {
    void operator()(heif_decoding_options* o) const { heif_decoding_options_free(o); }
};

// A file may store its colour premultiplied by alpha (the `prem` reference, ISO/IEC 23008-12,
// 6.4.8); libheif hands such bytes back as stored, and glTF wants straight alpha.
void unpremultiply(std::vector<uint8_t>& rgba) {
    for (size_t p = 0; p + 3 < rgba.size(); p += 4) {
        const unsigned alpha = rgba[p + 3];
        if (alpha == 0 || alpha == 255)
            continue;
        for (size_t c = 0; c < 3; ++c)
            rgba[p + c] = uint8_t(std::min(255u, (rgba[p + c] * 255u + alpha / 2) / alpha));
    }
}

std::string failure(const char* step, const heif_error& error) {
    std::string message = error.message && *error.message ? error.message : "libheif error";
    if (message.back() == '.') // libheif ends some messages with a full stop, ours go on
        message.pop_back();
    return std::string("cannot decode: AVIF ") + step + ": " + message;
}

} // namespace

DecodedImage decodeAvif(const uint8_t* bytes, size_t size, size_t maxPixels, bool headerOnly) {
    static LibheifSession session;
    DecodedImage out;
    std::unique_ptr<heif_context, ContextFree> context(heif_context_alloc());
    if (!context) {
        out.error = "cannot decode: AVIF: libheif has no context";
        return out;
    }
    // The bytes outlive the context: no copy.
    if (heif_error e =
            heif_context_read_from_memory_without_copy(context.get(), bytes, size, nullptr);
        e.code != heif_error_Ok) {
        out.error = failure("container", e);
        return out;
    }
    heif_image_handle* rawHandle = nullptr;
    if (heif_error e = heif_context_get_primary_image_handle(context.get(), &rawHandle);
        e.code != heif_error_Ok) {
        out.error = failure("primary image", e);
        return out;
    }
    std::unique_ptr<heif_image_handle, HandleRelease> handle(rawHandle);
    // The size after the file's crop and rotation, which is what decoding produces.
    const int width = heif_image_handle_get_width(handle.get());
    const int height = heif_image_handle_get_height(handle.get());
    if (width <= 0 || height <= 0) {
        out.error = "has no pixels";
        return out;
    }
    out.error = pixelLimitProblem(width, height, maxPixels);
    if (!out.error.empty())
        return out;
    if (headerOnly) {
        out.width = width;
        out.height = height;
        return out;
    }

    std::unique_ptr<heif_decoding_options, OptionsFree> options(heif_decoding_options_alloc());
    options->convert_hdr_to_8bit = 1; // 10- and 12-bit images become 8-bit like the rest
    heif_image* rawImage = nullptr;
    if (heif_error e = heif_decode_image(handle.get(), &rawImage, heif_colorspace_RGB,
                                         heif_chroma_interleaved_RGBA, options.get());
        e.code != heif_error_Ok) {
        out.error = failure("data", e);
        return out;
    }
    std::unique_ptr<heif_image, ImageRelease> image(rawImage);
    int stride = 0;
    const uint8_t* plane =
        heif_image_get_plane_readonly(image.get(), heif_channel_interleaved, &stride);
    if (!plane || heif_image_get_primary_width(image.get()) != width ||
        heif_image_get_primary_height(image.get()) != height || stride < width * 4) {
        out.error = "cannot decode: AVIF data: the decoded image is not " + std::to_string(width) +
                    "x" + std::to_string(height) + " RGBA";
        return out;
    }
    out.rgba.resize(size_t(width) * size_t(height) * 4);
    for (int y = 0; y < height; ++y)
        std::memcpy(&out.rgba[size_t(y) * size_t(width) * 4], plane + size_t(y) * size_t(stride),
                    size_t(width) * 4);
    if (heif_image_handle_is_premultiplied_alpha(handle.get()))
        unpremultiply(out.rgba);
    out.width = width;
    out.height = height;
    return out;
}

} // namespace penumbra
