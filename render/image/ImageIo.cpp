#include "render/image/ImageIo.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cctype>
#include <system_error>

#include <unistd.h>

namespace penumbra {

namespace {

// A corrupt header can claim any size; refuse what would not fit in memory rather than throw
// std::bad_alloc (16384 x 16384 is far above any render or reference here).
constexpr size_t kMaxPixels = size_t(16384) * 16384;

std::string lowerExtension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

std::string cannotWrite(const std::filesystem::path& path, const std::string& reason) {
    return path.string() + ": cannot write the image: " + reason;
}

// "" when the pixel vector holds exactly width * height RGBA pixels, else why not.
template <typename Image>
std::string shapeProblem(const Image& image) {
    if (image.width <= 0 || image.height <= 0)
        return "the image is " + sizeText(image.width, image.height);
    const size_t expected = size_t(image.width) * size_t(image.height) * 4;
    if (image.pixels.size() != expected)
        return "a " + sizeText(image.width, image.height) + " image needs " +
               std::to_string(expected) + " values, it holds " +
               std::to_string(image.pixels.size());
    return {};
}

std::string write(const std::filesystem::path& path, int width, int height, const void* data,
                  OIIO::TypeDesc stored, OIIO::TypeDesc given, int channels,
                  const char* colorSpace) {
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec)
            return cannotWrite(path, "cannot create its folder: " + ec.message());
    }
    // The format follows the final name; the pixels go to a temporary file beside it, renamed
    // over the final name once complete (rename within a folder is atomic), so a process
    // killed mid-write leaves no partial image under the real name.
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out)
        return cannotWrite(path, OIIO::geterror());
    const std::filesystem::path temporary = temporaryImageName(path);
    OIIO::ImageSpec spec(width, height, channels, stored);
    spec.attribute("oiio:ColorSpace", colorSpace);
    // Our alpha is straight, as PNG's is: without this OpenImageIO would divide colour by it.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    std::error_code ec;
    if (!out->open(temporary.string(), spec)) {
        std::filesystem::remove(temporary, ec);
        return cannotWrite(path, out->geterror());
    }
    const bool written = out->write_image(given, data);
    const bool closed = out->close();
    if (!written || !closed) {
        std::filesystem::remove(temporary, ec);
        return cannotWrite(path, out->geterror());
    }
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary, ec);
        return cannotWrite(path, "cannot rename " + temporary.string() + " to it: " + ec.message());
    }
    return {};
}

// Reads the first four channels of the first subimage into RGBA pixels of `type` (already
// filled with the opaque value, so files without alpha read as opaque), then spreads grey.
template <typename Image, typename Channel>
std::optional<Image> read(const std::filesystem::path& path, std::string& error,
                          std::string_view what, OIIO::TypeDesc type, Channel opaque) {
    const std::string prefix = path.string() + ": cannot read " + std::string(what) + ": ";
    // Keep PNG's straight alpha as it is; by default OpenImageIO multiplies colour by it.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) {
        error = prefix + OIIO::geterror();
        return std::nullopt;
    }
    const OIIO::ImageSpec& spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.deep ||
        size_t(spec.width) * size_t(spec.height) > kMaxPixels) {
        error = prefix + "unsupported image of " + sizeText(spec.width, spec.height) + " with " +
                std::to_string(spec.nchannels) + " channel(s)" + (spec.deep ? ", deep" : "");
        return std::nullopt;
    }
    Image image;
    image.width = spec.width;
    image.height = spec.height;
    image.pixels.assign(size_t(spec.width) * size_t(spec.height) * 4, opaque);
    const int channels = std::min(spec.nchannels, 4);
    if (!in->read_image(0, 0, 0, channels, type, image.pixels.data(), 4 * sizeof(Channel))) {
        error = prefix + in->geterror();
        return std::nullopt;
    }
    // Grey (and grey + alpha) files: the value in R, G and B, the alpha where it belongs.
    if (channels <= 2)
        for (size_t i = 0; i < image.pixels.size(); i += 4) {
            if (channels == 2)
                image.pixels[i + 3] = image.pixels[i + 1];
            image.pixels[i + 1] = image.pixels[i + 2] = image.pixels[i];
        }
    return image;
}

} // namespace

std::filesystem::path temporaryImageName(const std::filesystem::path& path) {
    const std::string name = "." + path.stem().string() + kTemporaryImageMark +
                             std::to_string(getpid()) + path.extension().string();
    return path.has_parent_path() ? path.parent_path() / name : std::filesystem::path(name);
}

bool isTemporaryImageOf(const std::filesystem::path& candidate, const std::filesystem::path& path) {
    const std::string name = candidate.filename().string();
    const std::string prefix = "." + path.stem().string() + kTemporaryImageMark;
    return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
           candidate.extension() == path.extension();
}

std::string writeImage8(const std::filesystem::path& path, const RgbaImage8& image) {
    if (std::string problem = shapeProblem(image); !problem.empty())
        return cannotWrite(path, problem);
    // JPEG has no alpha: drop it by writing three of the four channels.
    const std::string ext = lowerExtension(path);
    if (ext == ".jpg" || ext == ".jpeg") {
        std::vector<uint8_t> rgb(size_t(image.width) * image.height * 3);
        for (size_t i = 0; i < size_t(image.width) * image.height; ++i)
            std::copy_n(&image.pixels[i * 4], 3, &rgb[i * 3]);
        return write(path, image.width, image.height, rgb.data(), OIIO::TypeDesc::UINT8,
                     OIIO::TypeDesc::UINT8, 3, "sRGB");
    }
    return write(path, image.width, image.height, image.pixels.data(), OIIO::TypeDesc::UINT8,
                 OIIO::TypeDesc::UINT8, 4, "sRGB");
}

std::string writeImageF(const std::filesystem::path& path, const RgbaImageF& image) {
    if (std::string problem = shapeProblem(image); !problem.empty())
        return cannotWrite(path, problem);
    return write(path, image.width, image.height, image.pixels.data(), OIIO::TypeDesc::HALF,
                 OIIO::TypeDesc::FLOAT, 4, "Linear");
}

std::string writeImage(const std::filesystem::path& path, const RgbaImage8& display,
                       const RgbaImageF& linear) {
    const std::string ext = lowerExtension(path);
    if (ext == ".exr")
        return writeImageF(path, linear);
    if (ext == ".png" || ext == ".jpg" || ext == ".jpeg")
        return writeImage8(path, display);
    return cannotWrite(path, "unknown extension '" + ext + "' (use .png, .jpg or .exr)");
}

std::optional<RgbaImage8> readImage8(const std::filesystem::path& path, std::string& error,
                                     std::string_view what) {
    return read<RgbaImage8, uint8_t>(path, error, what, OIIO::TypeDesc::UINT8, 255);
}

std::optional<RgbaImageF> readImageF(const std::filesystem::path& path, std::string& error,
                                     std::string_view what) {
    return read<RgbaImageF, float>(path, error, what, OIIO::TypeDesc::FLOAT, 1.0f);
}

} // namespace penumbra
