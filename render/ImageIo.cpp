#include "render/ImageIo.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>

namespace penumbra {

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

template <typename Pixel>
std::string write(const std::filesystem::path& path, int width, int height, const Pixel* data,
                  OIIO::TypeDesc stored, OIIO::TypeDesc given, int channels, bool linear) {
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out)
        return "cannot write " + path.string() + ": " + OIIO::geterror();
    OIIO::ImageSpec spec(width, height, channels, stored);
    spec.attribute("oiio:ColorSpace", linear ? "Linear" : "sRGB");
    if (!out->open(path.string(), spec))
        return "cannot write " + path.string() + ": " + out->geterror();
    if (!out->write_image(given, data)) {
        std::string error = "cannot write " + path.string() + ": " + out->geterror();
        out->close();
        return error;
    }
    out->close();
    return {};
}

} // namespace

std::string writeImage8(const std::filesystem::path& path, const RgbaImage8& image) {
    // JPEG has no alpha: drop it by writing three of the four channels.
    const bool jpeg = lowerExtension(path) == ".jpg" || lowerExtension(path) == ".jpeg";
    if (jpeg) {
        std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
        for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
            std::copy_n(&image.pixels[i * 4], 3, &rgb[i * 3]);
        return write(path, image.width, image.height, rgb.data(), OIIO::TypeDesc::UINT8,
                     OIIO::TypeDesc::UINT8, 3, false);
    }
    return write(path, image.width, image.height, image.pixels.data(), OIIO::TypeDesc::UINT8,
                 OIIO::TypeDesc::UINT8, 4, false);
}

std::string writeImageF(const std::filesystem::path& path, const RgbaImageF& image) {
    return write(path, image.width, image.height, image.pixels.data(), OIIO::TypeDesc::HALF,
                 OIIO::TypeDesc::FLOAT, 4, true);
}

std::string writeImage(const std::filesystem::path& path, const RgbaImage8& display,
                       const RgbaImageF& linear) {
    const std::string ext = lowerExtension(path);
    if (ext == ".exr")
        return writeImageF(path, linear);
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg")
        return writeImage8(path, display);
    return "cannot write " + path.string() + ": unknown extension '" + ext +
           "' (use .png, .jpg or .exr)";
}

std::optional<RgbaImage8> readImage8(const std::filesystem::path& path, std::string& error) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        error = "cannot read " + path.string() + ": " + OIIO::geterror();
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    RgbaImage8 image;
    image.width = spec.width;
    image.height = spec.height;
    image.pixels.assign(size_t(spec.width) * spec.height * 4, 255);
    const int channels = std::min(spec.nchannels, 4);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::UINT8, image.pixels.data(), 4)) {
        error = "cannot read " + path.string() + ": " + in->geterror();
        return std::nullopt;
    }
    return image;
}

std::optional<RgbaImageF> readImageF(const std::filesystem::path& path, std::string& error) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) {
        error = "cannot read " + path.string() + ": " + OIIO::geterror();
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    RgbaImageF image;
    image.width = spec.width;
    image.height = spec.height;
    image.pixels.assign(size_t(spec.width) * spec.height * 4, 1.0f);
    const int channels = std::min(spec.nchannels, 4);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, image.pixels.data(),
                        4 * sizeof(float))) {
        error = "cannot read " + path.string() + ": " + in->geterror();
        return std::nullopt;
    }
    return image;
}

} // namespace penumbra
