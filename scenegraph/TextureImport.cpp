#include "TextureImport.h"

#include "GltfConstants.h"
#include "LoadError.h"

namespace penumbra {

std::vector<Image> importImages(const tinygltf::Model& model) {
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
        images.push_back(std::move(img));
    }
    return images;
}

std::vector<Texture> importTextures(const tinygltf::Model& model, size_t imageCount,
                                    std::vector<std::string>& warnings) {
    std::vector<Texture> textures;
    for (size_t i = 0; i < model.textures.size(); ++i) {
        const auto& src = model.textures[i];
        const std::string where = indexed("texture", i);
        Texture tex;
        tex.name = src.name;
        if (src.source >= 0) {
            if (size_t(src.source) >= imageCount)
                throw LoadError(where + ": source image " + std::to_string(src.source) +
                                " does not exist (" + std::to_string(imageCount) + " images)");
            tex.image = ImageId{uint32_t(src.source)};
        } else {
            warnings.push_back(where + " has no image it can use; drawn without it");
        }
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
