#include "MeshDecompression.h"

#include "DracoBoundedDecode.h"
#include "ExtensionValues.h"
#include "GltfConstants.h"
#include "LoadError.h"

#include <draco/attributes/attribute_quantization_transform.h>
#include <draco/mesh/mesh.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <memory>
#include <span>

namespace penumbra {
namespace {

using gltf::ComponentType;

// An integer member of an extension object; `fallback` when absent (-1: required).
int64_t integer(const tinygltf::Value& object, const char* key, int64_t fallback,
                const std::string& where) {
    if (!object.Has(key)) {
        if (fallback < 0)
            throw LoadError(where + ": " + key + " is missing");
        return fallback;
    }
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsInt() && !v.IsNumber())
        throw LoadError(where + ": " + key + " is not an integer");
    const double d = v.GetNumberAsDouble();
    if (!(d >= 0.0 && d <= 9.0e15) || d != double(int64_t(d)))
        throw LoadError(where + ": " + key + " is not a non-negative integer");
    return int64_t(d);
}

std::string text(const tinygltf::Value& object, const char* key, const std::string& fallback) {
    return object.Has(key) && object.Get(key).IsString() ? object.Get(key).Get<std::string>()
                                                         : fallback;
}

// The bytes of `buffer`'s range [offset, offset + length), checked.
std::span<const uint8_t> bufferRange(const tinygltf::Model& model, int64_t buffer, int64_t offset,
                                     int64_t length, const std::string& where) {
    if (buffer < 0 || size_t(buffer) >= model.buffers.size())
        throw LoadError(where + ": buffer " + std::to_string(buffer) + " does not exist");
    const auto& data = model.buffers[size_t(buffer)].data;
    if (size_t(offset) > data.size() || size_t(length) > data.size() - size_t(offset))
        throw LoadError(where + ": byteOffset+byteLength (" + std::to_string(offset + length) +
                        ") exceeds buffer " + std::to_string(buffer) + " (" +
                        std::to_string(data.size()) + " bytes)");
    return {data.data() + offset, size_t(length)};
}

// FNV-1a, 64 bits: a cheap hash to find equal decoded data.
uint64_t fnv1a(std::span<const uint8_t> bytes) {
    uint64_t hash = 0xcbf29ce484222325ull;
    for (uint8_t b : bytes)
        hash = (hash ^ b) * 0x100000001b3ull;
    return hash;
}

class Decompressor {
public:
    Decompressor(tinygltf::Model& model, const LoadLimits& limits, AccessorNotes& notes)
        : mModel(model), mLimits(limits), mNotes(notes) {}

    void run() {
        for (size_t v = 0; v < mModel.bufferViews.size(); ++v)
            decodeMeshoptView(v);
        for (size_t m = 0; m < mModel.meshes.size(); ++m)
            for (size_t p = 0; p < mModel.meshes[m].primitives.size(); ++p)
                decodeDracoPrimitive(mModel.meshes[m].primitives[p], "mesh " + std::to_string(m) +
                                                                         " primitive " +
                                                                         std::to_string(p));
    }

private:
    // Every decoded byte counts against one budget, so a small file cannot make the loader
    // allocate more than the limit on a file.
    std::vector<uint8_t> allocate(size_t bytes, const std::string& where) {
        if (bytes > mLimits.maxFileBytes - std::min(mDecodedBytes, mLimits.maxFileBytes))
            throw LoadError(where + ": decoded data (" + std::to_string(mDecodedBytes + bytes) +
                            " bytes in all) exceeds the limit of " +
                            std::to_string(mLimits.maxFileBytes));
        mDecodedBytes += bytes;
        return std::vector<uint8_t>(bytes, 0);
    }

    int addBuffer(std::vector<uint8_t> data) {
        tinygltf::Buffer buffer;
        buffer.data = std::move(data);
        mModel.buffers.push_back(std::move(buffer));
        return int(mModel.buffers.size() - 1);
    }

    // --- EXT_meshopt_compression / KHR_meshopt_compression ------------------------------

    void decodeMeshoptView(size_t viewIndex) {
        auto& view = mModel.bufferViews[viewIndex];
        const char* name = "KHR_meshopt_compression";
        const tinygltf::Value* ext = extensionValue(view.extensions, name);
        if (!ext) {
            name = "EXT_meshopt_compression";
            ext = extensionValue(view.extensions, name);
        }
        if (!ext)
            return;
        const std::string where = "bufferView " + std::to_string(viewIndex) + " " + name;
        if (!ext->IsObject())
            throw LoadError(where + ": the extension is not an object");
        const int64_t buffer = integer(*ext, "buffer", -1, where);
        const int64_t offset = integer(*ext, "byteOffset", 0, where);
        const int64_t length = integer(*ext, "byteLength", -1, where);
        const int64_t stride = integer(*ext, "byteStride", -1, where);
        const int64_t count = integer(*ext, "count", -1, where);
        const std::string mode = text(*ext, "mode", "");
        const std::string filter = text(*ext, "filter", "NONE");
        const std::span<const uint8_t> source = bufferRange(mModel, buffer, offset, length, where);

        if (size_t(count) > mLimits.maxAccessorElements)
            throw LoadError(where + ": count " + std::to_string(count) + " exceeds the limit of " +
                            std::to_string(mLimits.maxAccessorElements));
        if (mode == "ATTRIBUTES") {
            if (stride % 4 != 0 || stride < 4 || stride > 256)
                throw LoadError(where + ": byteStride " + std::to_string(stride) +
                                " must be a multiple of 4 in 4..256 for ATTRIBUTES");
        } else if (mode == "TRIANGLES" || mode == "INDICES") {
            if (stride != 2 && stride != 4)
                throw LoadError(where + ": byteStride " + std::to_string(stride) +
                                " must be 2 or 4 for " + mode);
            if (mode == "TRIANGLES" && count % 3 != 0)
                throw LoadError(where + ": count " + std::to_string(count) +
                                " is not a multiple of 3 for TRIANGLES");
        } else {
            throw LoadError(where + ": unknown mode '" + mode + "'");
        }
        const size_t decodedSize = size_t(count) * size_t(stride);
        if (decodedSize > view.byteLength)
            throw LoadError(where + ": count * byteStride (" + std::to_string(decodedSize) +
                            ") exceeds the bufferView's byteLength " +
                            std::to_string(view.byteLength));
        checkFilter(filter, mode, stride, where);
        // The first byte names the codec and its version (meshoptimizer's format: 0xA0 | v for
        // vertex data, 0xE0 | v for index buffers, 0xD0 | v for index sequences).
        if (mode == "ATTRIBUTES" && !source.empty() && (source[0] & 0xF0) == 0xA0 &&
            (source[0] & 0x0F) != 0)
            throw LoadError(where + ": vertex codec version " + std::to_string(source[0] & 0x0F) +
                            " is not supported (the meshoptimizer 0.18 decoder reads version 0; "
                            "version 1 needs 0.23 or later)");

        // The stream must be long enough for `count` before the output exists: with this a
        // file cannot make the loader allocate more than 64 x its meshopt streams' bytes
        // (plus what a bufferView declares past count * byteStride).
        const size_t minimum = minimumStreamBytes(mode, size_t(count), size_t(stride));
        if (source.size() < minimum)
            throw LoadError(where + ": the compressed stream (" + std::to_string(source.size()) +
                            " bytes) is too short for count " + std::to_string(count) + " (" +
                            mode + " needs at least " + std::to_string(minimum) + " bytes)");

        // The view's byteLength, zero-padded past count * byteStride, so accessors see the
        // view exactly as declared.
        std::vector<uint8_t> decoded = allocate(view.byteLength, where);
        int status = 0;
        if (mode == "ATTRIBUTES")
            status = meshopt_decodeVertexBuffer(decoded.data(), size_t(count), size_t(stride),
                                                source.data(), source.size());
        else if (mode == "TRIANGLES")
            status = meshopt_decodeIndexBuffer(decoded.data(), size_t(count), size_t(stride),
                                               source.data(), source.size());
        else
            status = meshopt_decodeIndexSequence(decoded.data(), size_t(count), size_t(stride),
                                                 source.data(), source.size());
        if (status != 0)
            throw LoadError(where +
                            ": the compressed stream does not decode (meshoptimizer "
                            "error " +
                            std::to_string(status) + ")");
        if (filter == "OCTAHEDRAL")
            meshopt_decodeFilterOct(decoded.data(), size_t(count), size_t(stride));
        else if (filter == "QUATERNION")
            meshopt_decodeFilterQuat(decoded.data(), size_t(count), size_t(stride));
        else if (filter == "EXPONENTIAL")
            meshopt_decodeFilterExp(decoded.data(), size_t(count), size_t(stride));
        view.buffer = addBuffer(std::move(decoded));
        view.byteOffset = 0;
    }

    // The shortest stream meshoptimizer 0.18 decodes for `count` elements of `stride` bytes.
    // TRIANGLES and INDICES: the decoders' own first check (a header byte, one byte per
    // triangle or index, a 16- or 4-byte tail). ATTRIBUTES (vertex codec 0): a header byte,
    // per block of vertices and per byte of the stride one 2-bit header per group of 16
    // vertices, and the tail (the last vertex, at least 32 bytes).
    static size_t minimumStreamBytes(const std::string& mode, size_t count, size_t stride) {
        if (mode == "TRIANGLES")
            return 1 + count / 3 + 16;
        if (mode == "INDICES")
            return 1 + count + 4;
        const size_t blockSize = std::min<size_t>((8192 / stride) & ~size_t(15), 256);
        const auto headerBytes = [](size_t vertices) {
            const size_t groups = (vertices + 15) / 16;
            return (groups + 3) / 4;
        };
        const size_t blocks = count / blockSize * headerBytes(blockSize) +
                              (count % blockSize ? headerBytes(count % blockSize) : 0);
        return 1 + blocks * stride + std::max<size_t>(stride, 32);
    }

    // The strides meshoptimizer's filters accept (it asserts on others).
    static void checkFilter(const std::string& filter, const std::string& mode, int64_t stride,
                            const std::string& where) {
        if (filter == "NONE")
            return;
        if (filter == "COLOR")
            throw LoadError(where + ": filter COLOR is not supported (the meshoptimizer 0.18 "
                                    "decoder has no color filter; it needs 0.23 or later)");
        if (filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL")
            throw LoadError(where + ": unknown filter '" + filter + "'");
        if (mode != "ATTRIBUTES")
            throw LoadError(where + ": filter " + filter + " is only allowed with ATTRIBUTES");
        const bool ok = filter == "OCTAHEDRAL"   ? stride == 4 || stride == 8
                        : filter == "QUATERNION" ? stride == 8
                                                 : stride % 4 == 0;
        if (!ok)
            throw LoadError(where + ": byteStride " + std::to_string(stride) +
                            " is not allowed with filter " + filter);
    }

    // --- KHR_draco_mesh_compression ------------------------------------------------------

    void decodeDracoPrimitive(tinygltf::Primitive& prim, const std::string& primName) {
        const tinygltf::Value* ext = extensionValue(prim.extensions, "KHR_draco_mesh_compression");
        if (!ext)
            return;
        const std::string where = primName + " KHR_draco_mesh_compression";
        if (!ext->IsObject() || !ext->Has("attributes") || !ext->Get("attributes").IsObject())
            throw LoadError(where + ": attributes is missing");
        const int64_t viewIndex = integer(*ext, "bufferView", -1, where);
        if (size_t(viewIndex) >= mModel.bufferViews.size())
            throw LoadError(where + ": bufferView " + std::to_string(viewIndex) +
                            " does not exist");
        const auto& view = mModel.bufferViews[size_t(viewIndex)];
        const std::string viewName = where + " bufferView " + std::to_string(viewIndex);
        const std::span<const uint8_t> source = bufferRange(
            mModel, view.buffer, int64_t(view.byteOffset), int64_t(view.byteLength), viewName);

        const bool triangles = gltf::Mode(prim.mode) == gltf::Mode::Triangles || prim.mode < 0;
        if (!triangles && gltf::Mode(prim.mode) != gltf::Mode::Points)
            throw LoadError(where + ": mode " + std::to_string(prim.mode) +
                            " cannot be Draco-compressed (only triangles and points)");
        const tinygltf::Value& attributes = ext->Get("attributes");
        const DracoBounds bounds = declaredBounds(prim, attributes, where);
        // POSITION stays quantized so that its grid (bits and range) can be read; dequantized
        // below with the decoder's own transform (dequantizedValues).
        std::unique_ptr<draco::PointCloud> cloud =
            decodeDracoBounded(source, triangles, bounds, true, viewName);
        const auto* mesh = dynamic_cast<const draco::Mesh*>(cloud.get());
        const size_t points = cloud->num_points();
        if (points > mLimits.maxAccessorElements)
            throw LoadError(viewName + ": " + std::to_string(points) +
                            " decoded points exceed the limit of " +
                            std::to_string(mLimits.maxAccessorElements));

        for (const std::string& semantic : attributes.Keys()) {
            const std::string w = where + " " + semantic;
            const auto it = prim.attributes.find(semantic);
            if (it == prim.attributes.end())
                throw LoadError(w + ": the primitive has no such attribute");
            const int64_t id = integer(attributes, semantic.c_str(), -1, where + " attributes");
            const draco::PointAttribute* att = cloud->GetAttributeByUniqueId(uint32_t(id));
            if (!att)
                throw LoadError(w + ": the Draco stream has no attribute with id " +
                                std::to_string(id));
            double step = 0.0;
            std::vector<uint8_t> data = attributeData(it->second, *att, points, step, w);
            it->second = place(it->second, std::move(data), step);
        }
        if (prim.indices >= 0) {
            if (!mesh)
                throw LoadError(where + ": a point cloud has no indices");
            std::vector<uint8_t> data = indexData(prim.indices, *mesh, where + " indices");
            prim.indices = place(prim.indices, std::move(data), 0.0);
        }
    }

    // What the primitive's accessors declare, checked against the decoded-data budget before
    // libdraco runs (the same bytes are charged again, one accessor at a time, as they are
    // written).
    DracoBounds declaredBounds(const tinygltf::Primitive& prim, const tinygltf::Value& attributes,
                               const std::string& where) {
        DracoBounds bounds;
        bounds.maxElements = mLimits.maxAccessorElements;
        uint64_t declaredBytes = 0;
        const auto accessorBytes = [&](int index, const std::string& w) -> uint64_t {
            if (index < 0 || size_t(index) >= mModel.accessors.size())
                throw LoadError(w + ": accessor " + std::to_string(index) + " does not exist");
            const auto& a = mModel.accessors[size_t(index)];
            const int comps = tinygltf::GetNumComponentsInType(uint32_t(a.type));
            const int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
            return uint64_t(a.count) * uint64_t(std::max(comps, 0)) * uint64_t(std::max(csize, 0));
        };
        for (const std::string& semantic : attributes.Keys()) {
            const auto it = prim.attributes.find(semantic);
            if (it == prim.attributes.end())
                throw LoadError(where + " " + semantic + ": the primitive has no such attribute");
            const uint64_t bytes = accessorBytes(it->second, where + " " + semantic);
            bounds.attributeBytes += bytes;
            declaredBytes += bytes;
            ++bounds.mappedAttributes;
            const size_t count = mModel.accessors[size_t(it->second)].count;
            const std::string name =
                "accessor " + std::to_string(it->second) + " (" + semantic + ")";
            if (!bounds.pointCount) {
                bounds.pointCount = count;
                bounds.pointAccessor = name;
            } else if (count != *bounds.pointCount) {
                throw LoadError(where + ": " + bounds.pointAccessor + " has count " +
                                std::to_string(*bounds.pointCount) + ", " + name + " has count " +
                                std::to_string(count) +
                                " (the attributes of a Draco primitive share one count)");
            }
        }
        if (prim.indices >= 0) {
            declaredBytes += accessorBytes(prim.indices, where + " indices");
            bounds.indexCount = mModel.accessors[size_t(prim.indices)].count;
            bounds.indexAccessor = prim.indices;
        }
        if (declaredBytes > mLimits.maxFileBytes - std::min(mDecodedBytes, mLimits.maxFileBytes))
            throw LoadError(
                where + ": decoded data (" + std::to_string(mDecodedBytes + declaredBytes) +
                " bytes in all) exceeds the limit of " + std::to_string(mLimits.maxFileBytes));
        return bounds;
    }

    // The declaration of accessor `index`, checked to describe `count` decoded elements.
    const tinygltf::Accessor& declared(int index, size_t count, const std::string& where) const {
        if (index < 0 || size_t(index) >= mModel.accessors.size())
            throw LoadError(where + ": accessor " + std::to_string(index) + " does not exist");
        const auto& a = mModel.accessors[size_t(index)];
        if (a.count != count)
            throw LoadError(where + ": accessor " + std::to_string(index) + " has count " +
                            std::to_string(a.count) + ", the Draco stream decodes " +
                            std::to_string(count));
        return a;
    }

    // Where a primitive's decoded data for accessor `index` goes; returns the accessor the
    // primitive reads from now on. KHR_draco_mesh_compression: a primitive's accessors hold
    // what that primitive's stream decodes. The first primitive to decode an accessor fills
    // it; a later one that decodes the same bytes shares them; one that decodes other bytes
    // gets its own copy of the accessor (glTF Transform merges accessors of equal values, e.g.
    // BoxVertexColors' POSITION and COLOR_0, which Draco then quantizes with different bits).
    int place(int index, std::vector<uint8_t> data, double step) {
        // Looked up by a hash of the bytes, so that a file with many primitives sharing one
        // accessor costs one comparison each, not one per earlier primitive.
        std::multimap<uint64_t, int>& holders = mDracoHolders[index];
        const uint64_t hash = fnv1a(data);
        for (auto [it, end] = holders.equal_range(hash); it != end; ++it) {
            const auto& a = mModel.accessors[size_t(it->second)];
            const auto& held =
                mModel.buffers[size_t(mModel.bufferViews[size_t(a.bufferView)].buffer)];
            if (held.data == data) {
                mDecodedBytes -= data.size(); // not kept
                return it->second;
            }
        }
        int target = index;
        if (!holders.empty()) {
            mModel.accessors.push_back(mModel.accessors[size_t(index)]);
            target = int(mModel.accessors.size() - 1);
            mNotes.copyOf[target] = index;
        }
        auto& a = mModel.accessors[size_t(target)];
        a.sparse.isSparse = false; // the decoded data is the whole accessor
        attach(a, std::move(data));
        if (step > 0.0)
            mNotes.quantizationStep[target] = step;
        holders.emplace(hash, target);
        return target;
    }

    void attach(tinygltf::Accessor& a, std::vector<uint8_t> data) {
        tinygltf::BufferView view;
        view.byteLength = data.size();
        view.buffer = addBuffer(std::move(data));
        mModel.bufferViews.push_back(view);
        a.bufferView = int(mModel.bufferViews.size() - 1);
        a.byteOffset = 0;
    }

    // Point p's value is values[mapping.mapped_index(p)] (the same attribute unless the loader
    // dequantized it into a copy, which keeps the original's value order).
    template <typename T>
    void convert(const draco::PointAttribute& mapping, const draco::PointAttribute& values,
                 size_t points, int comps, uint8_t* out, const std::string& where) {
        T value[16];
        for (size_t p = 0; p < points; ++p) {
            const draco::AttributeValueIndex v =
                mapping.mapped_index(draco::PointIndex(uint32_t(p)));
            if (!values.ConvertValue<T>(v, int8_t(comps), value))
                throw LoadError(where + ": value " + std::to_string(p) +
                                " cannot be converted to the accessor's type");
            std::memcpy(out + p * sizeof(T) * size_t(comps), value, sizeof(T) * size_t(comps));
        }
    }

    // A quantized attribute (the decoder left it so) as floats, by the same transform the
    // decoder applies, with `step` set to one grid step; null for any other attribute.
    static std::unique_ptr<draco::PointAttribute>
    dequantizedValues(const draco::PointAttribute& att, double& step, const std::string& where) {
        const draco::AttributeTransformData* transform = att.GetAttributeTransformData();
        if (!transform || transform->transform_type() != draco::ATTRIBUTE_QUANTIZATION_TRANSFORM)
            return nullptr;
        draco::AttributeQuantizationTransform quantization;
        if (!quantization.InitFromAttribute(att) || quantization.quantization_bits() < 1 ||
            quantization.quantization_bits() > 30) // libdraco's own limits
            throw LoadError(where + ": the Draco attribute's quantization does not decode");
        auto floats = std::make_unique<draco::PointAttribute>();
        floats->Init(att.attribute_type(), att.num_components(), draco::DT_FLOAT32, false,
                     att.size());
        if (!quantization.InverseTransformAttribute(att, floats.get()))
            throw LoadError(where + ": the Draco attribute's quantization does not decode (" +
                            std::to_string(quantization.quantization_bits()) + " bits)");
        step = double(quantization.range()) /
               double((uint64_t(1) << quantization.quantization_bits()) - 1);
        return floats;
    }

    // Accessor `index`'s bytes decoded from `att`, tightly packed; `step`: the attribute's
    // quantization step (0 when it was not quantized).
    std::vector<uint8_t> attributeData(int index, const draco::PointAttribute& att, size_t points,
                                       double& step, const std::string& where) {
        const tinygltf::Accessor& a = declared(index, points, where);
        const int comps = tinygltf::GetNumComponentsInType(uint32_t(a.type));
        const int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
        if (comps <= 0 || comps > 16 || csize <= 0)
            throw LoadError(where + ": accessor " + std::to_string(index) +
                            " has an unknown type or componentType");
        if (att.num_components() != comps)
            throw LoadError(where + ": the Draco attribute has " +
                            std::to_string(int(att.num_components())) + " components, accessor " +
                            std::to_string(index) + " has " + std::to_string(comps));
        const std::unique_ptr<draco::PointAttribute> floats = dequantizedValues(att, step, where);
        const draco::PointAttribute& values = floats ? *floats : att;
        std::vector<uint8_t> data = allocate(points * size_t(comps) * size_t(csize), where);
        switch (ComponentType(a.componentType)) {
        case ComponentType::Byte:
            convert<int8_t>(att, values, points, comps, data.data(), where);
            break;
        case ComponentType::UnsignedByte:
            convert<uint8_t>(att, values, points, comps, data.data(), where);
            break;
        case ComponentType::Short:
            convert<int16_t>(att, values, points, comps, data.data(), where);
            break;
        case ComponentType::UnsignedShort:
            convert<uint16_t>(att, values, points, comps, data.data(), where);
            break;
        case ComponentType::UnsignedInt:
            convert<uint32_t>(att, values, points, comps, data.data(), where);
            break;
        case ComponentType::Float:
            convert<float>(att, values, points, comps, data.data(), where);
            break;
        default:
            throw LoadError(where + ": componentType " + std::to_string(a.componentType) +
                            " is not a glTF 2.0 type");
        }
        return data;
    }

    std::vector<uint8_t> indexData(int index, const draco::Mesh& mesh, const std::string& where) {
        const size_t count = size_t(mesh.num_faces()) * 3;
        if (count > mLimits.maxAccessorElements)
            throw LoadError(where + ": " + std::to_string(count) +
                            " decoded indices exceed the limit of " +
                            std::to_string(mLimits.maxAccessorElements));
        const tinygltf::Accessor& a = declared(index, count, where);
        const int csize = tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType));
        if (!gltf::isIndexType(ComponentType(a.componentType)))
            throw LoadError(where + ": componentType " + std::to_string(a.componentType) +
                            " is not unsigned byte, short or int");
        std::vector<uint8_t> data = allocate(count * size_t(csize), where);
        const uint64_t maxValue = csize == 1 ? 0xFF : csize == 2 ? 0xFFFF : 0xFFFFFFFFu;
        for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
            const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
            for (int c = 0; c < 3; ++c) {
                const uint32_t value = face[c].value();
                if (value > maxValue)
                    throw LoadError(where + ": decoded index " + std::to_string(value) +
                                    " does not fit componentType " +
                                    std::to_string(a.componentType));
                std::memcpy(data.data() + (size_t(f) * 3 + size_t(c)) * size_t(csize), &value,
                            size_t(csize)); // little-endian: the low bytes come first
            }
        }
        return data;
    }

    tinygltf::Model& mModel;
    const LoadLimits& mLimits;
    AccessorNotes& mNotes;
    size_t mDecodedBytes = 0;
    // By file accessor: the accessors holding a Draco decoding of it (itself, then copies),
    // by a hash of their bytes.
    std::map<int, std::multimap<uint64_t, int>> mDracoHolders;
};

} // namespace

void decompressMeshes(tinygltf::Model& model, const LoadLimits& limits, AccessorNotes& notes) {
    Decompressor(model, limits, notes).run();
}

} // namespace penumbra
