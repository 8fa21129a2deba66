#include "TinygltfInput.h"

#include "DataUri.h"
#include "GltfConstants.h"
#include "LoadError.h"

namespace penumbra {
namespace {

constexpr const char* kPrefix = "penumbra:resource/";

bool isDataUri(const nlohmann::json& object) {
    const auto uri = object.find("uri");
    return uri != object.end() && uri->is_string() &&
           uri->get_ref<const std::string&>().rfind("data:", 0) == 0;
}

} // namespace

std::string resourceName(const std::string& path, const std::string& folder) {
    // tinygltf joins its base folder and the uri with one '/' (JoinPath).
    const std::string start = folder.empty() || folder.back() == '/' ? folder : folder + "/";
    if (path.size() <= start.size() || path.compare(0, start.size(), start) != 0)
        return {};
    const std::string rest = path.substr(start.size());
    return rest.rfind(kPrefix, 0) == 0 ? rest : std::string();
}

TinygltfInput prepareTinygltfInput(nlohmann::json doc, const GlbChunks* glb,
                                   const LoadLimits& limits) {
    TinygltfInput input;
    if (auto buffers = doc.find("buffers"); buffers != doc.end()) {
        input.bufferData.resize(buffers->size());
        for (size_t i = 0; i < buffers->size(); ++i) {
            auto& b = (*buffers)[i];
            const std::string where = "buffer " + std::to_string(i);
            const size_t length = b.value("byteLength", uint64_t(0)); // checked by precheckJson
            std::vector<uint8_t> data;
            if (isDataUri(b)) {
                DataUri decoded = decodeDataUri(b["uri"].get<std::string>(), limits.maxFileBytes);
                if (!decoded.error.empty())
                    throw LoadError(where + ": data URI: " + decoded.error);
                if (decoded.bytes.size() < length)
                    throw LoadError(where + ": data URI holds " +
                                    std::to_string(decoded.bytes.size()) +
                                    " bytes, less than its byteLength " + std::to_string(length));
                decoded.bytes.resize(length);
                data = std::move(decoded.bytes);
            } else if (!b.contains("uri") && i == 0 && glb && glb->hasBin) {
                data.assign(glb->bin.begin(), glb->bin.begin() + long(length));
            } else if (b.contains("uri")) {
                continue; // an external file: tinygltf reads it through the loader's callbacks
            }
            // else: no uri and no BIN chunk: no data; an error only if something reads it.
            const std::string name = kPrefix + std::string("buffer/") + std::to_string(i);
            // tinygltf refuses an empty file and wants exactly byteLength bytes: it gets one
            // byte, and the real data replaces it after parsing.
            b["uri"] = name;
            if (data.empty()) {
                b["byteLength"] = 1;
                input.served[name] = std::vector<uint8_t>(1, 0);
                input.bufferData[i] = std::vector<uint8_t>(); // put back: no data
            } else {
                b["byteLength"] = data.size();
                input.served[name] = std::move(data); // tinygltf's buffer gets these bytes
            }
        }
    }
    if (auto images = doc.find("images"); images != doc.end()) {
        input.imageUri.resize(images->size());
        input.imageError.resize(images->size());
        for (size_t i = 0; i < images->size(); ++i) {
            auto& img = (*images)[i];
            if (!isDataUri(img))
                continue;
            const std::string uri = img["uri"].get<std::string>();
            DataUri decoded = decodeDataUri(uri, limits.maxFileBytes);
            if (!decoded.error.empty() || decoded.bytes.empty()) {
                input.imageError[i] =
                    "data URI: " + (decoded.error.empty() ? "no data" : decoded.error);
                decoded.bytes.assign(1, 0); // tinygltf refuses an empty file
            }
            const std::string name = kPrefix + std::string("image/") + std::to_string(i);
            img["uri"] = name;
            input.served[name] = std::move(decoded.bytes);
            input.imageUri[i] = uri;
        }
    }
    if (auto meshes = doc.find("meshes"); meshes != doc.end()) {
        for (size_t m = 0; m < meshes->size(); ++m) {
            auto prims = (*meshes)[m].find("primitives");
            if (prims == (*meshes)[m].end() || !prims->is_array())
                continue;
            for (size_t p = 0; p < prims->size(); ++p) {
                auto& prim = (*prims)[p];
                const auto it = prim.is_object() ? prim.find("indices") : prim.end();
                if (it == prim.end())
                    continue;
                if (!it->is_number_integer())
                    throw LoadError("mesh " + std::to_string(m) + " primitive " +
                                    std::to_string(p) + ": indices is not an integer");
                input.indices.push_back({m, p, it->get<int>()});
                prim.erase("indices");
            }
        }
    }
    if (auto accessors = doc.find("accessors"); accessors != doc.end()) {
        for (size_t i = 0; i < accessors->size(); ++i) {
            auto& a = (*accessors)[i];
            const auto type = a.find("type"); // precheckJson checked that `a` is an object
            if (type == a.end() || !type->is_string() ||
                gltf::isAccessorType(type->get_ref<const std::string&>()))
                continue;
            input.unknownAccessorTypes[int(i)] = type->get<std::string>();
            *type = "SCALAR";
        }
    }
    input.json = doc.dump();
    return input;
}

void restoreAfterParse(TinygltfInput& input, tinygltf::Model& model) {
    for (size_t i = 0; i < input.bufferData.size() && i < model.buffers.size(); ++i) {
        if (model.buffers[i].uri.rfind(kPrefix, 0) == 0)
            model.buffers[i].uri.clear(); // a resource name, not the file's uri
        if (input.bufferData[i])
            model.buffers[i].data = std::move(*input.bufferData[i]);
    }
    for (size_t i = 0; i < input.imageUri.size() && i < model.images.size(); ++i)
        if (input.imageUri[i])
            model.images[i].uri = *input.imageUri[i];
    for (const auto& [index, name] : input.unknownAccessorTypes)
        if (size_t(index) < model.accessors.size())
            model.accessors[size_t(index)].type = -1; // no components: unreadable
    for (const auto& ix : input.indices)
        if (ix.mesh < model.meshes.size() && ix.primitive < model.meshes[ix.mesh].primitives.size())
            model.meshes[ix.mesh].primitives[ix.primitive].indices = ix.accessor;
}

} // namespace penumbra
