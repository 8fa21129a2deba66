#pragma once
// Internal to the loader: what the parsed tinygltf model cannot say about an accessor, learnt
// before parsing (the JSON tinygltf is handed) or while decoding compressed meshes, and needed
// by AccessorReader for its checks and messages.

#include <map>
#include <string>

namespace penumbra {

struct AccessorNotes {
    // Accessors whose `type` is not a glTF 2.0 type, with the file's spelling. tinygltf refuses
    // them, so it is handed SCALAR and the accessor's type is set to -1 after parsing: valid
    // while nothing reads the accessor (the validator's VALUE_NOT_IN_LIST is a warning).
    std::map<int, std::string> unknownTypes;
    // KHR_draco_mesh_compression accessors decoded from a quantized attribute: one step of the
    // quantization grid (range / (2^bits - 1)), by which decoded values may pass the declared
    // min/max (which describe the data before it was quantized).
    std::map<int, double> quantizationStep;
    // Accessors the loader added: a Draco primitive's own copy of an accessor that another
    // Draco primitive decodes differently, with the file's accessor it copies (for messages).
    std::map<int, int> copyOf;

    // The file's index of accessor `index` (the copied one for a copy).
    [[nodiscard]] int fileIndex(int index) const {
        const auto it = copyOf.find(index);
        return it == copyOf.end() ? index : it->second;
    }
};

} // namespace penumbra
