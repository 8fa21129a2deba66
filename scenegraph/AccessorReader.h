#pragma once
// Internal to the loader: reads glTF accessors into plain arrays, checking every offset,
// stride, count and sparse index against the buffers before touching a byte.

#include "GltfLoader.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace penumbra {

class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, const LoadLimits& limits)
        : mModel(model), mLimits(limits) {}

    // Components per element of accessor `index` (1 for SCALAR ... 16 for MAT4).
    [[nodiscard]] int components(int index, const std::string& where) const;
    size_t count(int index, const std::string& where) const;

    // Every element as `expectedComponents` floats; integer data is converted as glTF says
    // (normalized: c / max, clamped at -1 for signed types; otherwise the plain value).
    [[nodiscard]] std::vector<float> readFloats(int index, int expectedComponents,
                                                const std::string& where) const;
    // Throws when an element of `values` (this accessor's elements, as readFloats returned
    // them) lies outside the accessor's declared min/max, for accessors whose bounds the
    // loader uses (POSITION: the primitive's bounding box, hence culling, shadow fitting and
    // framing). The tolerance, 1e-5 of the component's magnitude, absorbs bounds printed
    // with fewer digits than a float has.
    void checkDeclaredBounds(int index, std::span<const float> values,
                             const std::string& where) const;
    // An index accessor (unsigned byte, short or int scalars).
    [[nodiscard]] std::vector<uint32_t> readIndices(int index, const std::string& where) const;

private:
    const tinygltf::Accessor& accessor(int index, const std::string& where) const;
    // Where the bytes of a bufferView-based block start, after checking that
    // offset + (count - 1) * stride + elementSize fits in the view.
    const uint8_t* viewData(int viewIndex, size_t byteOffset, size_t count, size_t elementSize,
                            size_t* stride, const std::string& what) const;

    const tinygltf::Model& mModel;
    const LoadLimits& mLimits;
};

} // namespace penumbra
