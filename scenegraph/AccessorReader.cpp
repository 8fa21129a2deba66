#include "AccessorReader.h"

#include "GltfConstants.h"
#include "LoadError.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

namespace penumbra {
namespace {

using gltf::ComponentType;

size_t componentSize(int type) {
    switch (ComponentType(type)) {
    case ComponentType::Byte:
    case ComponentType::UnsignedByte:
        return 1;
    case ComponentType::Short:
    case ComponentType::UnsignedShort:
        return 2;
    case ComponentType::UnsignedInt:
    case ComponentType::Float:
        return 4;
    default:
        return 0;
    }
}

template <typename T>
T readUnaligned(const uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return v;
}

// An integer component as glTF converts it for use: normalized: c / max, clamped at -1 for
// signed types; otherwise the plain value.
float dequantized(double stored, int type, bool normalized) {
    const float v = float(stored);
    if (!normalized)
        return v;
    switch (ComponentType(type)) {
    case ComponentType::Byte:
        return std::max(v / 127.0f, -1.0f);
    case ComponentType::UnsignedByte:
        return v / 255.0f;
    case ComponentType::Short:
        return std::max(v / 32767.0f, -1.0f);
    case ComponentType::UnsignedShort:
        return v / 65535.0f;
    default: // unsigned int and float are never normalized
        return v;
    }
}

// A component exactly as the buffer stores it.
double storedComponent(const uint8_t* p, int type) {
    switch (ComponentType(type)) {
    case ComponentType::Byte:
        return readUnaligned<int8_t>(p);
    case ComponentType::UnsignedByte:
        return readUnaligned<uint8_t>(p);
    case ComponentType::Short:
        return readUnaligned<int16_t>(p);
    case ComponentType::UnsignedShort:
        return readUnaligned<uint16_t>(p);
    case ComponentType::UnsignedInt:
        return readUnaligned<uint32_t>(p);
    default:
        return readUnaligned<float>(p);
    }
}

uint32_t readIndex(const uint8_t* p, int type) {
    switch (ComponentType(type)) {
    case ComponentType::UnsignedByte:
        return readUnaligned<uint8_t>(p);
    case ComponentType::UnsignedShort:
        return readUnaligned<uint16_t>(p);
    default:
        return readUnaligned<uint32_t>(p);
    }
}

std::string list(const std::vector<double>& v) {
    std::ostringstream out;
    for (size_t i = 0; i < v.size(); ++i)
        out << (i ? ", " : "[") << v[i];
    out << "]";
    return out.str();
}

} // namespace

std::string AccessorReader::accessorName(int index) const {
    return "accessor " + std::to_string(mNotes.fileIndex(index));
}

const tinygltf::Accessor& AccessorReader::accessor(int index, const std::string& where) const {
    if (index < 0 || size_t(index) >= mModel.accessors.size())
        throw LoadError(where + ": accessor " + std::to_string(index) + " does not exist (" +
                        std::to_string(mModel.accessors.size()) + " accessors)");
    const auto& a = mModel.accessors[size_t(index)];
    if (const auto it = mNotes.unknownTypes.find(index); it != mNotes.unknownTypes.end())
        throw LoadError(where + ": " + accessorName(index) + ": unknown type '" + it->second + "'");
    if (componentSize(a.componentType) == 0)
        throw LoadError(where + ": " + accessorName(index) + ": componentType " +
                        std::to_string(a.componentType) + " is not a glTF 2.0 type");
    if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) <= 0)
        throw LoadError(accessorName(index) + ": unknown type " + std::to_string(a.type));
    if (a.count > mLimits.maxAccessorElements)
        throw LoadError(accessorName(index) + ": count " + std::to_string(a.count) +
                        " exceeds the limit of " + std::to_string(mLimits.maxAccessorElements));
    return a;
}

int AccessorReader::components(int index, const std::string& where) const {
    return tinygltf::GetNumComponentsInType(uint32_t(accessor(index, where).type));
}

size_t AccessorReader::count(int index, const std::string& where) const {
    return accessor(index, where).count;
}

const uint8_t* AccessorReader::viewData(int viewIndex, size_t byteOffset, size_t count,
                                        size_t elementSize, size_t* stride,
                                        const std::string& what) const {
    if (viewIndex < 0 || size_t(viewIndex) >= mModel.bufferViews.size())
        throw LoadError(what + ": bufferView " + std::to_string(viewIndex) + " does not exist (" +
                        std::to_string(mModel.bufferViews.size()) + " bufferViews)");
    const auto& view = mModel.bufferViews[size_t(viewIndex)];
    const std::string viewName = "bufferView " + std::to_string(viewIndex);
    if (view.buffer < 0 || size_t(view.buffer) >= mModel.buffers.size())
        throw LoadError(viewName + ": buffer " + std::to_string(view.buffer) + " does not exist");
    const auto& data = mModel.buffers[size_t(view.buffer)].data;
    if (data.empty() && view.byteLength > 0)
        throw LoadError(what + ": " + viewName + ": buffer " + std::to_string(view.buffer) +
                        " has no data (no uri, and it is not the GLB BIN chunk)");
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
        throw LoadError(viewName + ": byteOffset+byteLength (" +
                        std::to_string(view.byteOffset + view.byteLength) + ") exceeds buffer " +
                        std::to_string(view.buffer) + " (" + std::to_string(data.size()) +
                        " bytes)");
    if (stride) {
        if (view.byteStride != 0 && view.byteStride < elementSize)
            throw LoadError(what + ": byteStride " + std::to_string(view.byteStride) + " of " +
                            viewName + " is smaller than the element (" +
                            std::to_string(elementSize) + " bytes)");
        *stride = view.byteStride != 0 ? view.byteStride : elementSize;
    }
    const size_t step = stride ? *stride : elementSize;
    if (count > 0) {
        // count <= 2^28 and step <= 2^8 keep this far from overflow.
        const size_t end = byteOffset + (count - 1) * step + elementSize;
        if (byteOffset > view.byteLength || end > view.byteLength)
            throw LoadError(what + ": byteOffset+count*stride (" + std::to_string(end) +
                            ") exceeds " + viewName + " (" + std::to_string(view.byteLength) +
                            " bytes)");
    }
    return data.data() + view.byteOffset + byteOffset;
}

template <typename Out, typename Read>
std::vector<Out> AccessorReader::readElements(int index, int expectedComponents,
                                              const std::string& where, Read read) const {
    const auto& a = accessor(index, where);
    const std::string name = where + ": " + accessorName(index);
    const int comps = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (comps != expectedComponents)
        throw LoadError(name + ": has " + std::to_string(comps) + " components, expected " +
                        std::to_string(expectedComponents));
    const size_t csize = componentSize(a.componentType);
    const size_t elementSize = csize * size_t(comps);
    std::vector<Out> out(a.count * size_t(comps), Out(0));

    if (a.bufferView >= 0) {
        size_t stride = 0;
        const uint8_t* base =
            viewData(a.bufferView, a.byteOffset, a.count, elementSize, &stride, name);
        for (size_t e = 0; e < a.count; ++e)
            for (int c = 0; c < comps; ++c)
                out[e * size_t(comps) + size_t(c)] =
                    read(base + e * stride + size_t(c) * csize, a.componentType);
    }

    if (a.sparse.isSparse) {
        const auto& sp = a.sparse;
        if (sp.count < 0 || size_t(sp.count) > a.count)
            throw LoadError(name + ": sparse count " + std::to_string(sp.count) +
                            " is outside 0.." + std::to_string(a.count));
        const size_t n = size_t(sp.count);
        const int itype = sp.indices.componentType;
        if (!gltf::isIndexType(ComponentType(itype)))
            throw LoadError(name + ": sparse indices componentType " + std::to_string(itype) +
                            " is not unsigned byte, short or int");
        if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
            throw LoadError(name + ": negative sparse byteOffset");
        const uint8_t* indices = viewData(sp.indices.bufferView, size_t(sp.indices.byteOffset), n,
                                          componentSize(itype), nullptr, name + " sparse indices");
        const uint8_t* values = viewData(sp.values.bufferView, size_t(sp.values.byteOffset), n,
                                         elementSize, nullptr, name + " sparse values");
        int64_t previous = -1;
        for (size_t s = 0; s < n; ++s) {
            const uint32_t target = readIndex(indices + s * componentSize(itype), itype);
            if (target >= a.count)
                throw LoadError(name + ": sparse index " + std::to_string(target) + " (entry " +
                                std::to_string(s) + ") >= count " + std::to_string(a.count));
            if (int64_t(target) <= previous)
                throw LoadError(name + ": sparse indices are not strictly increasing (entry " +
                                std::to_string(s) + ")");
            previous = target;
            for (int c = 0; c < comps; ++c)
                out[size_t(target) * size_t(comps) + size_t(c)] =
                    read(values + s * elementSize + size_t(c) * csize, a.componentType);
        }
    }
    return out;
}

std::vector<float> AccessorReader::readFloats(int index, int expectedComponents,
                                              const std::string& where) const {
    const bool normalized = accessor(index, where).normalized;
    return readElements<float>(index, expectedComponents, where,
                               [normalized](const uint8_t* p, int type) {
                                   return dequantized(storedComponent(p, type), type, normalized);
                               });
}

void AccessorReader::checkDeclaredBounds(int index, const std::string& where) const {
    const auto& a = accessor(index, where);
    const int comps = tinygltf::GetNumComponentsInType(uint32_t(a.type));
    if (a.minValues.size() != size_t(comps) || a.maxValues.size() != size_t(comps))
        return;
    const std::vector<double> values = readElements<double>(index, comps, where, storedComponent);
    const bool exact = ComponentType(a.componentType) != ComponentType::Float;
    const auto step = mNotes.quantizationStep.find(index);
    const double quantization = step == mNotes.quantizationStep.end() ? 0.0 : step->second;
    for (size_t c = 0; c < size_t(comps); ++c) {
        const double lo = a.minValues[c], hi = a.maxValues[c];
        const double slack =
            exact ? 0.0 : 1e-5 * std::max({std::abs(lo), std::abs(hi), hi - lo}) + quantization;
        for (size_t e = c; e < values.size(); e += size_t(comps)) {
            if (values[e] >= lo - slack && values[e] <= hi + slack)
                continue;
            std::ostringstream element;
            for (size_t k = 0; k < size_t(comps); ++k)
                element << (k ? ", " : "(") << values[e - c + k];
            std::string allowance;
            if (quantization > 0.0) {
                std::ostringstream text;
                text << " (allowing " << quantization
                     << ", one step of the Draco quantization grid)";
                allowance = text.str();
            }
            throw LoadError(where + ": " + accessorName(index) + ": element " +
                            std::to_string(e / size_t(comps)) + " " + element.str() +
                            ") is outside the declared min " + list(a.minValues) + " / max " +
                            list(a.maxValues) + allowance);
        }
    }
}

AccessorReader::Bounds AccessorReader::declaredBounds(int index, const std::string& where) const {
    const auto& a = accessor(index, where);
    const size_t comps = size_t(tinygltf::GetNumComponentsInType(uint32_t(a.type)));
    Bounds bounds;
    if (a.minValues.size() != comps || a.maxValues.size() != comps)
        return bounds;
    for (size_t c = 0; c < comps; ++c) {
        bounds.min.push_back(dequantized(a.minValues[c], a.componentType, a.normalized));
        bounds.max.push_back(dequantized(a.maxValues[c], a.componentType, a.normalized));
    }
    return bounds;
}

std::vector<uint32_t> AccessorReader::readIndices(int index, const std::string& where) const {
    const auto& a = accessor(index, where);
    const std::string name = where + ": indices " + accessorName(index);
    if (!gltf::isIndexType(ComponentType(a.componentType)))
        throw LoadError(name + ": componentType " + std::to_string(a.componentType) +
                        " is not unsigned byte, short or int");
    if (tinygltf::GetNumComponentsInType(uint32_t(a.type)) != 1)
        throw LoadError(name + ": indices must be SCALAR");
    if (a.sparse.isSparse) {
        // Rare but legal: read through the float path (exact below 2^24) and convert back.
        const auto values = readFloats(index, 1, where);
        return {values.begin(), values.end()};
    }
    if (a.bufferView < 0)
        return std::vector<uint32_t>(a.count, 0u);
    const size_t csize = componentSize(a.componentType);
    size_t stride = 0;
    const uint8_t* base = viewData(a.bufferView, a.byteOffset, a.count, csize, &stride, name);
    std::vector<uint32_t> out(a.count);
    for (size_t e = 0; e < a.count; ++e)
        out[e] = readIndex(base + e * stride, a.componentType);
    return out;
}

} // namespace penumbra
