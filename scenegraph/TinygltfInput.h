#pragma once
// Internal to the loader: what tinygltf is given. tinygltf 2.7 refuses several things the glTF
// spec allows: a buffer without a uri outside a GLB's first buffer (its data is only needed if
// something reads it), data URIs other than seven base64 media types, an index accessor without
// a bufferView (all zeros, or sparse on zeros; also every KHR_draco_mesh_compression primitive).
// So the loader parses the JSON itself, resolves those buffers and data URIs, and hands
// tinygltf a rewritten JSON in which they are names that the loader's file callbacks answer
// (`penumbra:resource/...`, a scheme no real URI may use: uriRefusal() refuses schemes), and
// the primitives' "indices" are taken out and put back after parsing. An accessor whose type is
// not a glTF 2.0 type (valid while nothing reads it) is handed over as SCALAR and its type set
// to -1 after parsing.

#include "GlbContainer.h"
#include "GltfLoader.h"

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace penumbra {

struct TinygltfInput {
    std::string json; // the JSON tinygltf parses
    // Bytes the file callbacks answer for each resource name in `json`.
    std::map<std::string, std::vector<uint8_t>> served;

    // Put back after parsing:
    // By buffer: the data to put back (a buffer without data); nullopt: tinygltf's is right.
    std::vector<std::optional<std::vector<uint8_t>>> bufferData;
    std::vector<std::optional<std::string>> imageUri; // the original data URIs
    std::vector<std::string> imageError;              // a data URI that did not decode
    // Filled while parsing, by image: why it has no pixels ("image 2 (a.webp): cannot decode:
    // ..."), or "" (it decoded, or only its header was read). May be shorter than the images.
    std::vector<std::string> imageProblem;
    // By image index: the mip levels 1.. an image file carried (DecodedImage::mipLevels).
    std::vector<std::vector<std::vector<uint8_t>>> imageMipLevels;
    struct PrimitiveIndices {
        size_t mesh, primitive;
        int accessor;
    };
    std::vector<PrimitiveIndices> indices;
    std::map<int, std::string> unknownAccessorTypes; // by accessor: the file's type
};

// The resource name a callback sees for `name` (folder/name), or "" when `path` is no resource.
std::string resourceName(const std::string& path, const std::string& folder);

// Resolves the GLB BIN chunk, buffers without data and data URIs in `doc` (checked by
// precheckJson) and rewrites it for tinygltf. Throws LoadError for a buffer whose data URI
// does not decode or is shorter than its byteLength; an image's becomes its imageProblem.
[[nodiscard]] TinygltfInput prepareTinygltfInput(nlohmann::json doc, const GlbChunks* glb,
                                                 const LoadLimits& limits);

// Puts back into the parsed model what prepareTinygltfInput() took out.
void restoreAfterParse(TinygltfInput& input, tinygltf::Model& model);

} // namespace penumbra
