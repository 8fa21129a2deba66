#include "TinygltfParse.h"

#include "AssetPath.h"
#include "GltfConstants.h"
#include "ImageDecoder.h"
#include "LoadError.h"
#include "ProgressStep.h"

#include <algorithm>

namespace penumbra {
namespace {

namespace fs = std::filesystem;

// State shared with tinygltf's callbacks (they receive it as user data).
struct CallbackContext {
    fs::path folder;
    const LoadOptions* options = nullptr;
    std::vector<std::string>* warnings = nullptr;
    TinygltfInput* input = nullptr; // the resources the loader resolved itself
};

std::vector<uint8_t>* servedResource(const std::string& path, const CallbackContext& ctx) {
    const std::string name = resourceName(path, ctx.folder.string());
    const auto it = name.empty() ? ctx.input->served.end() : ctx.input->served.find(name);
    return it == ctx.input->served.end() ? nullptr : &it->second;
}

// --- tinygltf callbacks: every external file goes through these ---------------------------

bool fileExists(const std::string& path, void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    if (servedResource(path, *ctx))
        return true;
    std::error_code ec;
    return fs::is_regular_file(path, ec) && isInsideFolder(path, ctx->folder);
}

std::string expandFilePath(const std::string& path, void*) {
    return path; // no "~" or environment expansion: a URI names a file in the asset folder
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    if (auto* served = servedResource(path, *ctx)) {
        // tinygltf reads each resource once: hand the bytes over instead of copying them.
        *out = std::move(*served);
        return true;
    }
    if (!isInsideFolder(path, ctx->folder)) {
        *err = "refusing to read outside the asset folder " + ctx->folder.string();
        return false;
    }
    try {
        *out = readFile(path, ctx->options->limits.maxFileBytes);
        return true;
    } catch (const LoadError& e) {
        *err = e.what();
        return false;
    }
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
    *err = "the loader never writes files";
    return false;
}

// Records why image `index` has no pixels, for importImages() and importTextures() to report
// (which depends on whether a texture has another image to fall back on).
void recordImageProblem(TinygltfInput& input, int index, std::string problem) {
    if (index < 0)
        return;
    if (input.imageProblem.size() <= size_t(index))
        input.imageProblem.resize(size_t(index) + 1);
    input.imageProblem[size_t(index)] = std::move(problem);
}

// Decodes with ImageDecoder.h (OpenImageIO, libwebp, libheif) instead of tinygltf's
// stb_image. A failed decode is not a parse failure: the model still loads without the image.
bool loadImageData(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                   const unsigned char* bytes, int size, void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    if (LoadProgress* progress = ctx->options->progress) {
        // Not thrown through tinygltf: parseWithTinygltf() turns the failed parse into the error.
        if (progress->cancelRequested())
            return false;
        progress->step();
    }
    const std::string where = "image " + std::to_string(index);
    if (index >= 0 && size_t(index) < ctx->input->imageError.size() &&
        !ctx->input->imageError[size_t(index)].empty()) {
        recordImageProblem(*ctx->input, index,
                           where + ": " + ctx->input->imageError[size_t(index)]);
        return true;
    }
    DecodedImage decoded =
        decodeImage(bytes, size_t(std::max(size, 0)), ctx->options->limits.maxImagePixels,
                    !ctx->options->decodeImages);
    if (!decoded.error.empty()) {
        const std::string source = image->uri.empty() ? ""
                                   : !resourceName(image->uri, "").empty()
                                       ? " (data URI)"
                                       : " (" + image->uri + ")";
        recordImageProblem(*ctx->input, index, where + source + ": " + decoded.error);
        return true;
    }
    image->width = decoded.width;
    image->height = decoded.height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = int(gltf::ComponentType::UnsignedByte);
    image->image = std::move(decoded.rgba);
    if (!decoded.mipLevels.empty() && index >= 0) {
        auto& levels = ctx->input->imageMipLevels;
        if (levels.size() <= size_t(index))
            levels.resize(size_t(index) + 1);
        levels[size_t(index)] = std::move(decoded.mipLevels);
    }
    return true;
}

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        if (end > start)
            lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

} // namespace

tinygltf::Model parseWithTinygltf(TinygltfInput& input, const std::filesystem::path& folder,
                                  const LoadOptions& options, std::vector<std::string>& warnings) {
    CallbackContext ctx;
    std::error_code ec;
    ctx.folder = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    ctx.options = &options;
    ctx.warnings = &warnings;
    ctx.input = &input;

    tinygltf::TinyGLTF gltf;
    gltf.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &ctx});
    gltf.SetImageLoader(&loadImageData, &ctx);
    gltf.SetPreserveImageChannels(false);

    // Always the JSON path: the loader split a GLB container itself and its BIN chunk is
    // served as a resource (TinygltfInput.h).
    tinygltf::Model model;
    std::string err, warn;
    const std::string baseDir = ctx.folder.string();
    const bool ok = gltf.LoadASCIIFromString(&model, &err, &warn, input.json.data(),
                                             unsigned(input.json.size()), baseDir);
    for (auto& line : splitLines(warn))
        warnings.push_back(line);
    stopIfCancelled(options.progress);
    if (!ok) {
        std::string message;
        for (const auto& l : splitLines(err))
            message += (message.empty() ? "" : "; ") + l;
        throw LoadError(message.empty() ? "tinygltf could not parse the file" : message);
    }
    return model;
}

} // namespace penumbra
