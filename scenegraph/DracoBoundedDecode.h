#pragma once
// Internal to the loader: libdraco 1.5.5 decoding whose stream counts are checked before
// libdraco allocates from them. libdraco sizes its corner table from the connectivity's face
// count, its point attributes from the point count and each attribute's component count and
// type, all read from the stream; a hostile stream of a few hundred bytes can declare
// billions. The decoder classes libdraco's Decoder uses are subclassed here, and each hook
// runs after libdraco has read the count but before it allocates from it:
//   DecodeConnectivity (meshes): the face count (and for edgebreaker the number of attribute
//     connectivity sets), peeked from the connectivity header of the bitstream versions
//     libdraco reads (1.x, 2.0, 2.1, 2.2);
//   DecodeGeometryData (point clouds): the point count;
//   DecodeAllAttributes: the point count and every attribute's decoded size, once the
//     attribute descriptors are read and before any attribute buffer exists.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace draco {
class PointCloud;
}

namespace penumbra {

// What the glTF side declares for one Draco-compressed primitive.
struct DracoBounds {
    std::optional<uint64_t> indexCount; // the indices accessor's count, if the primitive has one
    int indexAccessor = -1;
    std::optional<uint64_t> pointCount; // the count of the first mapped attribute's accessor
    std::string pointAccessor;          // "accessor 0 (POSITION)", for messages
    size_t mappedAttributes = 0;        // attributes the extension maps
    uint64_t attributeBytes = 0;        // bytes the mapped attribute accessors declare
    uint64_t maxElements = 0;           // LoadLimits::maxAccessorElements
};

// The stream's attributes may decode to this many times the bytes the mapped accessors
// declare (room for a wider stored type and attributes the extension does not map), and at
// least kDracoAttributeFloorBytes.
inline constexpr uint64_t kDracoAttributeFactor = 4;
inline constexpr uint64_t kDracoAttributeFloorBytes = 64 * 1024;

// Decodes a Draco mesh (or, when `triangles` is false, a point cloud or a mesh) with the counts
// checked against `bounds`. Throws LoadError, prefixed with `where`, on a count out of bounds or
// a stream that does not decode. With `keepPositionQuantized`, attributes of type POSITION stay
// as the stream stores them (libdraco's skip_attribute_transform): a quantized one keeps its
// integers and its quantization parameters (PointAttribute::GetAttributeTransformData).
std::unique_ptr<draco::PointCloud> decodeDracoBounded(std::span<const uint8_t> stream,
                                                      bool triangles, const DracoBounds& bounds,
                                                      bool keepPositionQuantized,
                                                      const std::string& where);

} // namespace penumbra
