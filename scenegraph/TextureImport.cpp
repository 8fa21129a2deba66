#include "TextureImport.h"

#include "ExtensionValues.h"
#include "GltfConstants.h"
#include "LoadError.h"

#include <algorithm>

namespace penumbra {

namespace {

// The extensions that give a texture another image than its `source`, in the order they are
// tried.
constexpr const char* kImageExtensions[] = {"EXT_texture_avif", "EXT_texture_webp",
                                            "KHR_texture_basisu"};

bool isRequired(const tinygltf::Model& model, const std::string& extension) {
    return std::find(model.extensionsRequired.begin(), model.extensionsRequired.end(), extension) !=
           model.extensionsRequired.end();
}

// Why image `index` cannot be drawn ("image 1 (a.webp): cannot decode: ..."), or "" when it
// can (decoded, or only its header read on purpose).
std::string imageProblem(const tinygltf::Model& model, const std::vector<std::string>& problems,
                         size_t index) {
    if (index < problems.size() && !problems[index].empty())
        return problems[index];
    const auto& image = model.images[index];
    if (image.component == 4) // set by the image callback once the image (or its header) read
        return {};
    return "image " + std::to_string(index) + (image.uri.empty() ? "" : " (" + image.uri + ")") +
           ": its file was not read";
}

// The image an extension names for texture `texture`, or -1 when the texture has none.
int extensionSource(const tinygltf::Texture& texture, const char* extension) {
    const tinygltf::Value* value = extensionValue(texture.extensions, extension);
    return value ? int(numberOr(*value, "source", -1.0)) : -1;
}

// Whether image `index` is named only by textures' kImageExtensions (whose import
// reports it with what the texture falls back on) and by no texture's own source.
bool onlyAnExtensionSource(const tinygltf::Model& model, int index) {
    bool named = false;
    for (const auto& texture : model.textures) {
        if (texture.source == index)
            return false;
        for (const char* extension : kImageExtensions)
            named = named || extensionSource(texture, extension) == index;
    }
    return named;
}

} // namespace

std::vector<Image> importImages(const tinygltf::Model& model,
                                const std::vector<std::string>& problems,
                                std::vector<std::string>& warnings) {
    std::vector<Image> images;
    for (size_t i = 0; i < model.images.size(); ++i) {
        const auto& src = model.images[i];
        Image img;
        img.name = src.name;
        img.source = src.bufferView >= 0 ? "bufferView " + std::to_string(src.bufferView)
                     : src.uri.rfind("data:", 0) == 0 ? "data URI"
                                                      : src.uri;
        img.width = src.width > 0 ? src.width : 0;
        img.height = src.height > 0 ? src.height : 0;
        if (src.component == 4 && src.bits == 8 &&
            src.image.size() == size_t(img.width) * size_t(img.height) * 4)
            img.pixels = src.image;
        if (i < problems.size() && !problems[i].empty() && !onlyAnExtensionSource(model, int(i)))
            warnings.push_back(problems[i] + "; drawn without it");
        images.push_back(std::move(img));
    }
    return images;
}

std::vector<Texture> importTextures(const tinygltf::Model& model,
                                    const std::vector<std::string>& imageProblems,
                                    std::vector<std::string>& warnings) {
    const size_t imageCount = model.images.size();
    std::vector<Texture> textures;
    for (size_t i = 0; i < model.textures.size(); ++i) {
        const auto& src = model.textures[i];
        const std::string where = indexed("texture", i);
        Texture tex;
        tex.name = src.name;
        // An extension's image first, when it can be drawn; else the next one, then `source`.
        const char* chosenBy = nullptr;
        std::vector<std::string> passedOver; // "EXT_texture_webp image 1 (...): why"
        for (const char* extension : kImageExtensions) {
            const int image = extensionSource(src, extension);
            if (image < 0)
                continue;
            if (size_t(image) >= imageCount) // not reached: checkReferences() refuses it
                throw LoadError(where + " " + extension + ": source image " +
                                std::to_string(image) + " does not exist");
            const std::string problem = imageProblem(model, imageProblems, size_t(image));
            if (problem.empty()) {
                tex.image = ImageId{uint32_t(image)};
                chosenBy = extension;
                break;
            }
            if (isRequired(model, extension))
                throw LoadError(where + ": " + extension + " " + problem + "; the file requires " +
                                extension + ", so the texture has no fallback");
            passedOver.push_back(std::string(extension) + " " + problem);
        }
        if (!chosenBy && src.source >= 0) {
            if (size_t(src.source) >= imageCount)
                throw LoadError(where + ": source image " + std::to_string(src.source) +
                                " does not exist (" + std::to_string(imageCount) + " images)");
            tex.image = ImageId{uint32_t(src.source)};
        }
        const std::string instead =
            chosenBy ? "; using its " + std::string(chosenBy) + " image " +
                           std::to_string(tex.image.value) + " instead"
            : tex.image.valid()
                ? "; using its source image " + std::to_string(src.source) + " instead"
                : "; it has no other image and is drawn without one";
        for (const std::string& p : passedOver)
            warnings.push_back(where + ": " + p + instead);
        if (!tex.image.valid() && passedOver.empty())
            warnings.push_back(where + " has no image it can use; drawn without it");
        if (src.sampler >= 0) {
            if (size_t(src.sampler) >= model.samplers.size())
                throw LoadError(where + ": sampler " + std::to_string(src.sampler) +
                                " does not exist");
            tex.sampler = convertSampler(model.samplers[size_t(src.sampler)]);
        }
        textures.push_back(std::move(tex));
    }
    return textures;
}

Sampler convertSampler(const tinygltf::Sampler& s) {
    using gltf::SamplerFilter;
    Sampler out;
    out.magFilter =
        SamplerFilter(s.magFilter) == SamplerFilter::Nearest ? Filter::Nearest : Filter::Linear;
    switch (SamplerFilter(s.minFilter)) {
    case SamplerFilter::Nearest:
        out = {out.magFilter, Filter::Nearest, MipFilter::None};
        break;
    case SamplerFilter::Linear:
        out = {out.magFilter, Filter::Linear, MipFilter::None};
        break;
    case SamplerFilter::NearestMipmapNearest:
        out = {out.magFilter, Filter::Nearest, MipFilter::Nearest};
        break;
    case SamplerFilter::LinearMipmapNearest:
        out = {out.magFilter, Filter::Linear, MipFilter::Nearest};
        break;
    case SamplerFilter::NearestMipmapLinear:
        out = {out.magFilter, Filter::Nearest, MipFilter::Linear};
        break;
    default: // LinearMipmapLinear, and unset (-1): trilinear
        out = {out.magFilter, Filter::Linear, MipFilter::Linear};
        break;
    }
    auto wrap = [](int w) {
        using gltf::SamplerWrap;
        return SamplerWrap(w) == SamplerWrap::ClampToEdge      ? Wrap::ClampToEdge
               : SamplerWrap(w) == SamplerWrap::MirroredRepeat ? Wrap::MirroredRepeat
                                                               : Wrap::Repeat;
    };
    out.wrapS = wrap(s.wrapS);
    out.wrapT = wrap(s.wrapT);
    return out;
}

} // namespace penumbra
