#pragma once
// Internal to the loader: reading extension objects, which tinygltf leaves as untyped JSON
// values (tinygltf::Value).

#include <tiny_gltf.h>

namespace penumbra {

// The extension `name` of an object, or null when the object has none.
inline const tinygltf::Value* extensionValue(const tinygltf::ExtensionMap& map, const char* name) {
    const auto it = map.find(name);
    return it == map.end() ? nullptr : &it->second;
}

// The number `key` of `object`; `fallback` when it is absent or not a number.
inline double numberOr(const tinygltf::Value& object, const char* key, double fallback) {
    if (!object.IsObject() || !object.Has(key))
        return fallback;
    const tinygltf::Value& v = object.Get(key);
    return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : fallback;
}

} // namespace penumbra
