#include "DracoBoundedDecode.h"

#include "LoadError.h"

#include <draco/compression/config/compression_shared.h>
#include <draco/compression/mesh/mesh_edgebreaker_decoder.h>
#include <draco/compression/mesh/mesh_sequential_decoder.h>
#include <draco/compression/point_cloud/point_cloud_kd_tree_decoder.h>
#include <draco/compression/point_cloud/point_cloud_sequential_decoder.h>
#include <draco/core/varint_decoding.h>
#include <draco/mesh/mesh.h>

#include <algorithm>

namespace penumbra {
namespace {

constexpr uint16_t version(int major, int minor) {
    return uint16_t(DRACO_BITSTREAM_VERSION(major, minor));
}

// Reads a count the way libdraco does for `bitstream`: a little-endian uint32 before
// `varintFrom`, a varint from it on.
bool readCount(draco::DecoderBuffer& in, uint16_t bitstream, uint16_t varintFrom, uint32_t& out) {
    if (bitstream < varintFrom)
        return in.Decode(&out);
    return draco::DecodeVarint(&out, &in);
}

// The checks shared by every decoder; each returns an empty string when the count is in bounds.
class CountCheck {
public:
    explicit CountCheck(const DracoBounds& bounds) : mBounds(bounds) {}

    std::string faces(uint64_t faces) const {
        const uint64_t indices = faces * 3;
        if (mBounds.indexCount) {
            if (indices != *mBounds.indexCount)
                return "the Draco stream declares " + std::to_string(faces) + " faces (" +
                       std::to_string(indices) + " indices), but indices accessor " +
                       std::to_string(mBounds.indexAccessor) + " has count " +
                       std::to_string(*mBounds.indexCount);
            return {};
        }
        // Without indices the faces are not read; they still may not outnumber the points.
        const uint64_t limit = mBounds.pointCount
                                   ? std::min(*mBounds.pointCount, mBounds.maxElements)
                                   : mBounds.maxElements;
        if (faces > limit)
            return "the Draco stream declares " + std::to_string(faces) +
                   " faces, more than the limit of " + std::to_string(limit) +
                   " for a primitive without indices";
        return {};
    }

    std::string points(uint64_t points) const {
        if (mBounds.pointCount) {
            if (points != *mBounds.pointCount)
                return "the Draco stream declares " + std::to_string(points) + " points, but " +
                       mBounds.pointAccessor + " has count " + std::to_string(*mBounds.pointCount);
        } else if (points > mBounds.maxElements) {
            return "the Draco stream declares " + std::to_string(points) +
                   " points, more than the limit of " + std::to_string(mBounds.maxElements);
        }
        return {};
    }

    std::string attributeSets(uint32_t sets) const {
        if (sets > mBounds.mappedAttributes)
            return "the Draco stream declares " + std::to_string(sets) +
                   " attribute connectivity sets, more than the " +
                   std::to_string(mBounds.mappedAttributes) + " attributes the extension maps";
        return {};
    }

    // Once the descriptors are read: what every attribute buffer will take.
    std::string attributes(const draco::PointCloud& cloud) const {
        if (std::string problem = points(cloud.num_points()); !problem.empty())
            return problem;
        uint64_t bytes = 0;
        for (int32_t i = 0; i < cloud.num_attributes(); ++i) {
            const draco::PointAttribute* att = cloud.attribute(i);
            // libdraco reads a DT_BOOL value by loading a stream byte as a bool, undefined
            // behaviour for bytes other than 0 and 1 (the payload fuzzer found it); no glTF
            // accessor holds bools.
            if (att->data_type() == draco::DT_BOOL)
                return "the Draco stream's attribute " + std::to_string(i) +
                       " has data type bool, which no glTF accessor holds";
            const int32_t size = draco::DataTypeLength(att->data_type());
            bytes += uint64_t(cloud.num_points()) * uint64_t(att->num_components()) *
                     uint64_t(std::max(size, 0));
        }
        const uint64_t allowed =
            std::max(kDracoAttributeFactor * mBounds.attributeBytes, kDracoAttributeFloorBytes);
        if (bytes > allowed)
            return "the Draco stream's " + std::to_string(cloud.num_attributes()) +
                   " attributes would decode to " + std::to_string(bytes) +
                   " bytes, more than the " + std::to_string(allowed) + " allowed (" +
                   std::to_string(kDracoAttributeFactor) + " x the " +
                   std::to_string(mBounds.attributeBytes) +
                   " bytes the mapped attribute accessors declare)";
        return {};
    }

private:
    const DracoBounds& mBounds;
};

// A libdraco decoder whose DecodeAllAttributes first checks the attributes. `problem` holds
// the reason when a hook stopped the decoding.
template <class Base>
class Bounded : public Base {
public:
    explicit Bounded(const DracoBounds& bounds) : check(bounds) {}
    CountCheck check;
    std::string problem;

protected:
    bool refuse(std::string reason) {
        problem = std::move(reason);
        return problem.empty();
    }

    bool DecodeAllAttributes() override {
        return refuse(check.attributes(*this->point_cloud())) && Base::DecodeAllAttributes();
    }
};

// The sequential mesh connectivity starts with the face and point counts.
class BoundedSequentialMesh final : public Bounded<draco::MeshSequentialDecoder> {
public:
    using Bounded::Bounded;

protected:
    bool DecodeConnectivity() override {
        draco::DecoderBuffer peek = *buffer();
        uint32_t faces = 0, points = 0;
        if (readCount(peek, bitstream_version(), version(2, 2), faces) &&
            readCount(peek, bitstream_version(), version(2, 2), points)) {
            if (!refuse(check.faces(faces)) || !refuse(check.points(points)))
                return false;
        }
        return MeshSequentialDecoder::DecodeConnectivity();
    }
};

// The edgebreaker connectivity (after the traversal type, which InitializeDecoder read):
// [new vertices, before 2.2], encoded vertices, faces, attribute connectivity sets.
class BoundedEdgebreakerMesh final : public Bounded<draco::MeshEdgebreakerDecoder> {
public:
    using Bounded::Bounded;

protected:
    bool DecodeConnectivity() override {
        draco::DecoderBuffer peek = *buffer();
        const uint16_t v = bitstream_version();
        uint32_t newVertices = 0, vertices = 0, faces = 0;
        uint8_t sets = 0;
        if ((v >= version(2, 2) || readCount(peek, v, version(2, 0), newVertices)) &&
            readCount(peek, v, version(2, 0), vertices) &&
            readCount(peek, v, version(2, 0), faces) && peek.Decode(&sets)) {
            if (!refuse(check.faces(faces)) || !refuse(check.attributeSets(sets)))
                return false;
        }
        return MeshEdgebreakerDecoder::DecodeConnectivity();
    }
};

// Both point cloud encodings start their geometry data with an int32 point count.
template <class Base>
class BoundedPointCloud final : public Bounded<Base> {
public:
    using Bounded<Base>::Bounded;

protected:
    bool DecodeGeometryData() override {
        draco::DecoderBuffer peek = *this->buffer();
        int32_t points = 0;
        if (peek.Decode(&points) && points >= 0 && !this->refuse(this->check.points(points)))
            return false;
        return Base::DecodeGeometryData();
    }
};

template <class Decoder, class Geometry>
std::unique_ptr<draco::PointCloud> run(draco::DecoderBuffer& buffer, const DracoBounds& bounds,
                                       bool keepPositionQuantized, const std::string& where) {
    Decoder decoder(bounds);
    auto geometry = std::make_unique<Geometry>();
    draco::DecoderOptions options;
    if (keepPositionQuantized) // what draco::Decoder::SetSkipAttributeTransform sets
        options.SetAttributeBool(draco::GeometryAttribute::POSITION, "skip_attribute_transform",
                                 true);
    const draco::Status status = decoder.Decode(options, &buffer, geometry.get());
    if (!decoder.problem.empty())
        throw LoadError(where + ": " + decoder.problem);
    if (!status.ok())
        throw LoadError(where + ": the Draco stream does not decode (" + status.error_msg_string() +
                        ")");
    return geometry;
}

} // namespace

std::unique_ptr<draco::PointCloud> decodeDracoBounded(std::span<const uint8_t> stream,
                                                      bool triangles, const DracoBounds& bounds,
                                                      bool keepPositionQuantized,
                                                      const std::string& where) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(stream.data()), stream.size());
    draco::DecoderBuffer headerBuffer = buffer;
    draco::DracoHeader header;
    if (const draco::Status status = draco::PointCloudDecoder::DecodeHeader(&headerBuffer, &header);
        !status.ok())
        throw LoadError(where + ": the Draco stream does not decode (" + status.error_msg_string() +
                        ")");
    // The choice libdraco's Decoder makes: a point cloud primitive may hold a mesh stream.
    if (header.encoder_type == draco::TRIANGULAR_MESH) {
        if (header.encoder_method == draco::MESH_SEQUENTIAL_ENCODING)
            return run<BoundedSequentialMesh, draco::Mesh>(buffer, bounds, keepPositionQuantized,
                                                           where);
        if (header.encoder_method == draco::MESH_EDGEBREAKER_ENCODING)
            return run<BoundedEdgebreakerMesh, draco::Mesh>(buffer, bounds, keepPositionQuantized,
                                                            where);
        throw LoadError(where + ": the Draco stream has unknown mesh encoding method " +
                        std::to_string(int(header.encoder_method)));
    }
    if (header.encoder_type != draco::POINT_CLOUD)
        throw LoadError(where + ": the Draco stream has unknown geometry type " +
                        std::to_string(int(header.encoder_type)));
    if (triangles)
        throw LoadError(where + ": the Draco stream is a point cloud, the primitive draws "
                                "triangles");
    if (header.encoder_method == draco::POINT_CLOUD_SEQUENTIAL_ENCODING)
        return run<BoundedPointCloud<draco::PointCloudSequentialDecoder>, draco::PointCloud>(
            buffer, bounds, keepPositionQuantized, where);
    if (header.encoder_method == draco::POINT_CLOUD_KD_TREE_ENCODING)
        return run<BoundedPointCloud<draco::PointCloudKdTreeDecoder>, draco::PointCloud>(
            buffer, bounds, keepPositionQuantized, where);
    throw LoadError(where + ": the Draco stream has unknown point cloud encoding method " +
                    std::to_string(int(header.encoder_method)));
}

} // namespace penumbra
