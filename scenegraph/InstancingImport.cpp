#include "InstancingImport.h"

#include "LoadError.h"
#include "Transform.h"

#include <cmath>
#include <optional>

namespace penumbra {

std::vector<glm::dmat4> importInstances(const tinygltf::Node& node, const AccessorReader& accessors,
                                        const std::string& where) {
    const auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
    if (ext == node.extensions.end())
        return {};
    const std::string w = where + " EXT_mesh_gpu_instancing";
    const tinygltf::Value& value = ext->second;
    if (!value.IsObject() || !value.Has("attributes") || !value.Get("attributes").IsObject())
        throw LoadError(w + ": has no attributes object");
    const tinygltf::Value& attributes = value.Get("attributes");

    std::optional<size_t> count;
    auto read = [&](const char* name, int components) -> std::vector<float> {
        if (!attributes.Has(name))
            return {};
        const tinygltf::Value& index = attributes.Get(name);
        if (!index.IsInt() && !index.IsNumber())
            throw LoadError(w + " " + name + ": is not an accessor index");
        const std::string aw = w + " " + name;
        std::vector<float> values = accessors.readFloats(index.GetNumberAsInt(), components, aw);
        const size_t n = values.size() / size_t(components);
        if (count && *count != n)
            throw LoadError(aw + ": " + std::to_string(n) +
                            " instances, but another attribute has " + std::to_string(*count));
        count = n;
        for (size_t i = 0; i < values.size(); ++i)
            if (!std::isfinite(values[i]))
                throw LoadError(aw + ": instance " + std::to_string(i / size_t(components)) +
                                " is not finite");
        return values;
    };
    const std::vector<float> translation = read("TRANSLATION", 3);
    const std::vector<float> rotation = read("ROTATION", 4);
    const std::vector<float> scale = read("SCALE", 3);
    if (!count)
        throw LoadError(w + ": has none of TRANSLATION, ROTATION and SCALE");

    std::vector<glm::dmat4> instances(*count);
    for (size_t i = 0; i < *count; ++i) {
        Transform trs;
        if (!translation.empty())
            trs.translation = {translation[i * 3], translation[i * 3 + 1], translation[i * 3 + 2]};
        if (!rotation.empty()) {
            const glm::dquat q(rotation[i * 4 + 3], rotation[i * 4], rotation[i * 4 + 1],
                               rotation[i * 4 + 2]);
            const double length = glm::length(q);
            if (!(length > 0.0))
                throw LoadError(w + " ROTATION: instance " + std::to_string(i) +
                                " is a zero quaternion");
            trs.rotation = q / length; // normalized integers carry rounding off unit length
        }
        if (!scale.empty())
            trs.scale = {scale[i * 3], scale[i * 3 + 1], scale[i * 3 + 2]};
        instances[i] = trs.toMatrix();
    }
    return instances;
}

} // namespace penumbra
