// penumbra-compress-gltf: writes a copy of a small glTF whose meshes are compressed with
// KHR_draco_mesh_compression (libdraco's encoder, edgebreaker or sequential connectivity,
// lossless: no quantization) or
// EXT_meshopt_compression (libmeshoptimizer's encoder: vertex and index codecs, NORMAL with
// the exponential filter). The output is one .gltf with its buffer in a data URI.
//
// It is a test-data tool, not a general converter: every accessor must be a tightly packed
// float or unsigned short/int accessor of a triangle primitive, with POSITION, NORMAL and
// TEXCOORD_0 attributes only; anything else is refused.

#include "scenegraph/AssetPath.h"
#include "scenegraph/DataUri.h"
#include "scenegraph/GltfConstants.h"
#include "scenegraph/LoadError.h"

#include "common/CommandLine.h"

#include <CLI/CLI.hpp>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

// A test-data tool reads small files: 256 MiB is far beyond any of them.
constexpr size_t kMaxInputBytes = size_t(256) << 20;

// The loader's own readers (scenegraph/AssetPath.h, DataUri.h), with the file in the message.
std::vector<uint8_t> readInput(const fs::path& path) {
    try {
        return penumbra::readFile(path, kMaxInputBytes);
    } catch (const penumbra::LoadError& e) {
        throw std::runtime_error(path.string() + ": " + e.what());
    }
}

std::vector<uint8_t> decodeBuffer(const std::string& uri, size_t index) {
    penumbra::DataUri data = penumbra::decodeDataUri(uri, kMaxInputBytes);
    if (!data.error.empty())
        throw std::runtime_error("buffer " + std::to_string(index) + ": " + data.error);
    return std::move(data.bytes);
}

void appendAligned(std::vector<uint8_t>& bin, const void* data, size_t size) {
    while (bin.size() % 4)
        bin.push_back(0);
    const auto* p = static_cast<const uint8_t*>(data);
    bin.insert(bin.end(), p, p + size);
}

class Source {
public:
    explicit Source(const fs::path& path) : doc(json::parse(readInput(path))) {
        for (const auto& b : doc["buffers"]) {
            const std::string uri = b.at("uri");
            if (uri.rfind("data:", 0) == 0)
                buffers.push_back(decodeBuffer(uri, buffers.size()));
            else
                buffers.push_back(readInput(path.parent_path() / uri));
        }
    }

    // The accessor's bytes, which must be tightly packed.
    std::vector<uint8_t> bytes(int index) const {
        const json& a = doc["accessors"].at(size_t(index));
        const json& v = doc["bufferViews"].at(a.at("bufferView").get<size_t>());
        const size_t size = a.at("count").get<size_t>() * elementSize(a);
        if (v.value("byteStride", elementSize(a)) != elementSize(a) || a.contains("sparse"))
            throw std::runtime_error("accessor " + std::to_string(index) + " is not tight");
        const auto& buffer = buffers.at(v.at("buffer").get<size_t>());
        const size_t offset = v.value("byteOffset", size_t(0)) + a.value("byteOffset", size_t(0));
        return {buffer.begin() + long(offset), buffer.begin() + long(offset + size)};
    }

    static size_t components(const json& a) {
        const std::string t = a.at("type");
        return t == "SCALAR" ? 1 : t == "VEC2" ? 2 : t == "VEC3" ? 3 : t == "VEC4" ? 4 : 0;
    }
    static size_t elementSize(const json& a) {
        using penumbra::gltf::ComponentType;
        const auto c = ComponentType(a.at("componentType").get<int>());
        return components(a) * (c == ComponentType::Float || c == ComponentType::UnsignedInt ? 4
                                : c == ComponentType::UnsignedShort                          ? 2
                                                                                             : 0);
    }

    json doc;
    std::vector<std::vector<uint8_t>> buffers;
};

json compressDraco(const Source& src, std::vector<uint8_t>& bin, bool sequential) {
    json out = src.doc;
    out["bufferViews"] = json::array();
    for (auto& mesh : out["meshes"]) {
        for (auto& prim : mesh["primitives"]) {
            if (prim.value("mode", 4) != 4 || !prim.contains("indices"))
                throw std::runtime_error("only indexed triangle primitives are supported");
            const int positionAccessor = prim["attributes"].at("POSITION");
            const size_t n = out["accessors"][size_t(positionAccessor)]["count"];
            draco::Mesh dm;
            dm.set_num_points(uint32_t(n));
            json ids = json::object();
            for (const auto& [name, accessor] : prim["attributes"].items()) {
                const auto type = name == "POSITION" ? draco::GeometryAttribute::POSITION
                                  : name == "NORMAL" ? draco::GeometryAttribute::NORMAL
                                  : name == "TEXCOORD_0"
                                      ? draco::GeometryAttribute::TEX_COORD
                                      : throw std::runtime_error("unsupported attribute " + name);
                json& a = out["accessors"][accessor.get<size_t>()];
                if (a["componentType"] != int(penumbra::gltf::ComponentType::Float) ||
                    a["count"] != n)
                    throw std::runtime_error(name + " must be float with POSITION's count");
                const std::vector<uint8_t> data = src.bytes(accessor);
                const int comps = int(Source::components(a));
                draco::GeometryAttribute ga;
                ga.Init(type, nullptr, int8_t(comps), draco::DT_FLOAT32, false,
                        sizeof(float) * size_t(comps), 0);
                const int id = dm.AddAttribute(ga, true, uint32_t(n));
                for (size_t i = 0; i < n; ++i)
                    dm.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(uint32_t(i)),
                                                        data.data() +
                                                            i * sizeof(float) * size_t(comps));
                ids[name] = dm.attribute(id)->unique_id();
                a.erase("bufferView");
                a.erase("byteOffset");
            }
            json& indices = out["accessors"][prim["indices"].get<size_t>()];
            const std::vector<uint8_t> data = src.bytes(prim["indices"]);
            const bool wide =
                indices["componentType"] == int(penumbra::gltf::ComponentType::UnsignedInt);
            for (size_t f = 0; f < indices["count"].get<size_t>() / 3; ++f) {
                draco::Mesh::Face face;
                for (int c = 0; c < 3; ++c) {
                    uint32_t v = 0;
                    std::memcpy(&v, data.data() + (f * 3 + size_t(c)) * (wide ? 4 : 2),
                                wide ? 4 : 2);
                    face[c] = draco::PointIndex(v);
                }
                dm.AddFace(face);
            }
            indices.erase("bufferView");
            indices.erase("byteOffset");

            draco::Encoder encoder;
            encoder.SetSpeedOptions(5, 5);
            if (sequential) // the other connectivity coding libdraco writes
                encoder.SetEncodingMethod(draco::MESH_SEQUENTIAL_ENCODING);
            draco::EncoderBuffer encoded;
            if (const auto status = encoder.EncodeMeshToBuffer(dm, &encoded); !status.ok())
                throw std::runtime_error("draco: " + status.error_msg_string());
            appendAligned(bin, encoded.data(), encoded.size());
            out["bufferViews"].push_back({{"buffer", 0},
                                          {"byteOffset", bin.size() - encoded.size()},
                                          {"byteLength", encoded.size()}});
            prim["extensions"]["KHR_draco_mesh_compression"] = {
                {"bufferView", out["bufferViews"].size() - 1}, {"attributes", ids}};
        }
    }
    out["extensionsUsed"].push_back("KHR_draco_mesh_compression");
    out["extensionsRequired"].push_back("KHR_draco_mesh_compression");
    return out;
}

json compressMeshopt(const Source& src, std::vector<uint8_t>& bin) {
    json out = src.doc;
    // Which accessor each bufferView holds, and whether it is indices or a NORMAL.
    std::map<size_t, std::pair<int, std::string>> use;
    for (const auto& mesh : out["meshes"])
        for (const auto& prim : mesh["primitives"]) {
            for (const auto& [name, accessor] : prim["attributes"].items())
                use[out["accessors"][accessor.get<size_t>()]["bufferView"]] = {accessor, name};
            if (prim.contains("indices"))
                use[out["accessors"][prim["indices"].get<size_t>()]["bufferView"]] = {
                    prim["indices"], "indices"};
        }
    size_t fallbackLength = 0;
    for (size_t v = 0; v < out["bufferViews"].size(); ++v) {
        json& view = out["bufferViews"][v];
        if (!use.count(v))
            throw std::runtime_error("bufferView " + std::to_string(v) + " is not mesh data");
        const auto& [accessor, name] = use[v];
        const json& a = out["accessors"][size_t(accessor)];
        if (a.value("byteOffset", 0) != 0)
            throw std::runtime_error("accessor byteOffset must be 0");
        std::vector<uint8_t> data = src.bytes(accessor);
        const size_t count = a["count"];
        const size_t stride = Source::elementSize(a);
        std::vector<uint8_t> encoded;
        json ext = {{"buffer", 0}, {"byteStride", stride}, {"count", count}};
        if (name == "indices") {
            std::vector<unsigned> indices(count);
            for (size_t i = 0; i < count; ++i)
                std::memcpy(&indices[i], data.data() + i * stride, stride); // little-endian
            encoded.resize(meshopt_encodeIndexBufferBound(count, count));
            encoded.resize(
                meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), indices.data(), count));
            ext["mode"] = "TRIANGLES";
        } else {
            if (name == "NORMAL") { // 16-bit mantissas: the filter is lossy, as in real files
                std::vector<float> values(count * 3);
                std::memcpy(values.data(), data.data(), data.size());
                meshopt_encodeFilterExp(data.data(), count, stride, 16, values.data());
                ext["filter"] = "EXPONENTIAL";
            }
            encoded.resize(meshopt_encodeVertexBufferBound(count, stride));
            encoded.resize(meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), data.data(),
                                                      count, stride));
            ext["mode"] = "ATTRIBUTES";
        }
        if (encoded.empty())
            throw std::runtime_error("meshoptimizer could not encode bufferView " +
                                     std::to_string(v));
        appendAligned(bin, encoded.data(), encoded.size());
        ext["byteOffset"] = bin.size() - encoded.size();
        ext["byteLength"] = encoded.size();
        while (fallbackLength % 4)
            ++fallbackLength;
        view = {{"buffer", 1},
                {"byteOffset", fallbackLength},
                {"byteLength", data.size()},
                {"extensions", {{"EXT_meshopt_compression", ext}}}};
        if (name != "indices")
            view["byteStride"] = stride;
        fallbackLength += data.size();
    }
    out["buffers"] = json::array();
    out["buffers"].push_back(json::object());
    out["buffers"].push_back({{"byteLength", fallbackLength},
                              {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}});
    out["extensionsUsed"].push_back("EXT_meshopt_compression");
    out["extensionsRequired"].push_back("EXT_meshopt_compression");
    return out;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Compress a small glTF's meshes with Draco or meshoptimizer (test data)"};
    std::string method;
    fs::path input, output;
    app.add_option("--method", method,
                   "draco (edgebreaker connectivity), draco-sequential or meshopt")
        ->required()
        ->check(CLI::IsMember({"draco", "draco-sequential", "meshopt"}));
    app.add_option("input", input, "source .gltf")->required()->check(CLI::ExistingFile);
    app.add_option("output", output, "compressed .gltf to write")->required();
    if (std::optional<int> exitCode = penumbra::parseCommandLine(app, argc, argv))
        return *exitCode;
    try {
        const Source src(input);
        std::vector<uint8_t> bin;
        json out = method == "meshopt" ? compressMeshopt(src, bin)
                                       : compressDraco(src, bin, method == "draco-sequential");
        out["asset"]["generator"] = "penumbra-compress-gltf --method " + method;
        out["buffers"][0] = {
            {"byteLength", bin.size()},
            {"uri", "data:application/octet-stream;base64," + penumbra::encodeBase64(bin)}};
        std::ofstream(output) << out.dump(1) << "\n";
    } catch (const std::exception& e) {
        std::cerr << "penumbra-compress-gltf: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
