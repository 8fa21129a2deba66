#pragma once
// Textures (an image plus a sampler) and decoded images.

#include "Ids.h"

#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

enum class Filter { Nearest, Linear };
enum class MipFilter { None, Nearest, Linear };
enum class Wrap { Repeat, ClampToEdge, MirroredRepeat };

struct Sampler {
    Filter magFilter = Filter::Linear;
    Filter minFilter = Filter::Linear;
    MipFilter mipFilter = MipFilter::Linear; // glTF leaves it to the viewer when unset: trilinear
    Wrap wrapS = Wrap::Repeat;
    Wrap wrapT = Wrap::Repeat;
};

struct Texture {
    std::string name;
    ImageId image;
    Sampler sampler;
};

// How the renderer must interpret an image's values. Base colour and emissive images are sRGB
// encoded (glTF 2.0, 3.9.2); every other use is linear. Mixed: used both ways.
enum class ColorSpace { Linear, Srgb, Mixed };

struct Image {
    std::string name;
    std::string source; // the URI or "bufferView N", for messages
    int width = 0;
    int height = 0;
    std::vector<uint8_t> pixels; // RGBA8, rows top to bottom, as decoded by OpenImageIO
    // Levels 1.. (each half the last, at least 1x1, down to 1x1) when the file carries its own
    // full mip chain (a KTX2 image); empty: the renderer makes the chain from `pixels`.
    std::vector<std::vector<uint8_t>> mipLevels;
    ColorSpace colorSpace = ColorSpace::Linear;
    bool decoded() const { return !pixels.empty(); }
};

} // namespace penumbra
