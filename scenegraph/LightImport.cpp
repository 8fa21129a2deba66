#include "LightImport.h"

#include "LoadError.h"

#include <cmath>
#include <numbers>

namespace penumbra {

ImportedLights importLights(const tinygltf::Model& model, std::vector<std::string>& warnings) {
    ImportedLights imported;
    for (size_t i = 0; i < model.lights.size(); ++i) {
        const auto& src = model.lights[i];
        const std::string where = indexed("light", i);
        Light light;
        light.name = src.name;
        if (src.type == "directional")
            light.type = LightType::Directional;
        else if (src.type == "point")
            light.type = LightType::Point;
        else if (src.type == "spot")
            light.type = LightType::Spot;
        else {
            warnings.push_back(where + ": unknown type '" + src.type +
                               "' (KHR_lights_punctual defines directional, point and spot); "
                               "the light is ignored");
            imported.byFileIndex.push_back(LightId::invalid());
            continue;
        }
        if (src.color.size() == 3)
            light.color = {src.color[0], src.color[1], src.color[2]};
        light.intensity = float(src.intensity);
        light.range = float(src.range);
        light.innerConeAngle = float(src.spot.innerConeAngle);
        light.outerConeAngle = float(src.spot.outerConeAngle);
        if (!std::isfinite(light.intensity) || light.intensity < 0.0f)
            throw LoadError(where + ": intensity " + std::to_string(src.intensity) +
                            " is not a finite non-negative number");
        if (light.type == LightType::Spot &&
            !(light.innerConeAngle >= 0.0f && light.innerConeAngle <= light.outerConeAngle &&
              light.outerConeAngle <= std::numbers::pi_v<float> / 2 + 1e-6f))
            throw LoadError(where + ": spot cone angles inner " +
                            std::to_string(light.innerConeAngle) + " / outer " +
                            std::to_string(light.outerConeAngle) +
                            " must satisfy 0 <= inner <= outer <= pi/2");
        imported.byFileIndex.push_back(LightId{imported.lights.size()});
        imported.lights.push_back(light);
    }
    return imported;
}

} // namespace penumbra
