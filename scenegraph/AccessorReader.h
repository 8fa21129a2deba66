#pragma once
// Internal to the loader: reads glTF accessors into plain arrays, checking every offset,
// stride, count and sparse index against the buffers before touching a byte.

#include "AccessorNotes.h"
#include "GltfLoader.h"

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, const LoadLimits& limits,
                   const AccessorNotes& notes)
        : mModel(model), mLimits(limits), mNotes(notes) {}

    // Components per element of accessor `index` (1 for SCALAR ... 16 for MAT4).
    [[nodiscard]] int components(int index, const std::string& where) const;
    size_t count(int index, const std::string& where) const;

    // Every element as `expectedComponents` floats; integer data is converted as glTF says
    // (normalized: c / max, clamped at -1 for signed types; otherwise the plain value).
    [[nodiscard]] std::vector<float> readFloats(int index, int expectedComponents,
                                                const std::string& where) const;
    // Throws when an element lies outside the accessor's declared min/max, for accessors whose
    // bounds the loader uses (POSITION: the primitive's bounding box, hence culling, shadow
    // fitting and framing). glTF 2.0 (3.6.2.5): min/max bound the values stored in the buffer
    // (after sparse substitution); `normalized` does not apply to them. So integer accessors
    // compare their stored integers exactly. Float accessors allow 1e-5 of the component's
    // magnitude, for bounds printed with fewer digits than a float has, plus one quantization
    // step for Draco-decoded data (AccessorNotes::quantizationStep).
    void checkDeclaredBounds(int index, const std::string& where) const;
    // The declared min/max as the values readFloats() returns (normalized integers converted
    // the same way); both empty when the accessor declares no complete min/max.
    struct Bounds {
        std::vector<double> min, max;
    };
    [[nodiscard]] Bounds declaredBounds(int index, const std::string& where) const;
    // An index accessor (unsigned byte, short or int scalars).
    [[nodiscard]] std::vector<uint32_t> readIndices(int index, const std::string& where) const;

private:
    const tinygltf::Accessor& accessor(int index, const std::string& where) const;
    std::string accessorName(int index) const;
    // Every element of accessor `index`, each component as `read(bytes, componentType)` gives
    // it, sparse values substituted.
    template <typename Out, typename Read>
    std::vector<Out> readElements(int index, int expectedComponents, const std::string& where,
                                  Read read) const;
    // Where the bytes of a bufferView-based block start, after checking that
    // offset + (count - 1) * stride + elementSize fits in the view.
    const uint8_t* viewData(int viewIndex, size_t byteOffset, size_t count, size_t elementSize,
                            size_t* stride, const std::string& what) const;

    const tinygltf::Model& mModel;
    const LoadLimits& mLimits;
    const AccessorNotes& mNotes;
};

} // namespace penumbra
