#include "render/core/ToneMap.h"

namespace penumbra {

glm::vec3 toneMap(glm::vec3 c, ToneMapping mapping) {
    switch (mapping) {
    case ToneMapping::Clamp:
        return c;
    case ToneMapping::Reinhard:
        return c / (1.0f + c);
    case ToneMapping::Aces:
        // Narkowicz 2015, "ACES Filmic Tone Mapping Curve".
        return glm::clamp((c * (2.51f * c + 0.03f)) / (c * (2.43f * c + 0.59f) + 0.14f), 0.0f,
                          1.0f);
    }
    return c;
}

} // namespace penumbra
