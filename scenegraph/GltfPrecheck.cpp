#include "GltfPrecheck.h"

#include "AssetPath.h"
#include "GltfConstants.h"
#include "IntegralNumbers.h"
#include "LoadError.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>

namespace penumbra {
namespace {

bool isSupported(const std::string& name) {
    const auto& list = supportedExtensions();
    return std::find(list.begin(), list.end(), name) != list.end();
}

// A non-negative integer member, or `fallback` when absent; throws for other types.
uint64_t unsignedMember(const nlohmann::json& object, const char* key, uint64_t fallback,
                        const std::string& where) {
    const auto it = object.find(key);
    if (it == object.end())
        return fallback;
    if (!it->is_number_integer() && !it->is_number_unsigned())
        throw LoadError(where + ": " + key + " is not an integer");
    if (it->is_number_integer() && it->get<int64_t>() < 0)
        throw LoadError(where + ": " + key + " is negative (" + std::to_string(it->get<int64_t>()) +
                        ")");
    return it->get<uint64_t>();
}

// The document, or a LoadError with nlohmann's message less its "[json.exception...]" tag.
nlohmann::json parseJson(std::string_view text) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::parse_error& e) {
        // e.what() reads "[json.exception.parse_error.101] parse error at line 3, column 7: …"
        std::string what = e.what();
        const auto cut = what.find("] ");
        throw LoadError("JSON syntax error: " +
                        (cut == std::string::npos ? what : what.substr(cut + 2)));
    } catch (const nlohmann::json::exception& e) { // e.g. a number that overflows a double
        std::string what = e.what();
        const auto cut = what.find("] ");
        throw LoadError("JSON error: " + (cut == std::string::npos ? what : what.substr(cut + 2)));
    }
    if (!doc.is_object())
        throw LoadError("the JSON top level is not an object");
    return doc;
}

// asset.version is 2.x; every required extension is supported (unsupported optional ones are
// warnings).
void checkAssetAndExtensions(const nlohmann::json& doc, std::vector<std::string>& warnings) {
    const auto asset = doc.find("asset");
    if (asset == doc.end() || !asset->is_object() || !asset->contains("version") ||
        !(*asset)["version"].is_string())
        throw LoadError("asset.version is missing");
    const std::string version = (*asset)["version"];
    if (version.rfind("2.", 0) != 0)
        throw LoadError("asset.version is '" + version + "': only glTF 2.0 is supported");

    if (auto req = doc.find("extensionsRequired"); req != doc.end() && req->is_array())
        for (const auto& e : *req)
            if (e.is_string() && !isSupported(e.get<std::string>()))
                throw LoadError("requires extension " + e.get<std::string>() +
                                ", which Penumbra does not support");
    if (auto used = doc.find("extensionsUsed"); used != doc.end() && used->is_array())
        for (const auto& e : *used)
            if (e.is_string() && !isSupported(e.get<std::string>()))
                warnings.push_back("extension " + e.get<std::string>() +
                                   " is not supported and is ignored");
}

// The top-level array `key`, empty when absent; throws when it is not an array.
const nlohmann::json& topArray(const nlohmann::json& doc, const char* key) {
    static const nlohmann::json empty = nlohmann::json::array();
    const auto it = doc.find(key);
    if (it == doc.end())
        return empty;
    if (!it->is_array())
        throw LoadError(std::string(key) + " is not an array");
    return *it;
}

// Each buffer's byteLength within the limit and its uri allowed (or, for a GLB's first
// buffer, within the BIN chunk); returns the byteLengths.
std::vector<uint64_t> checkBuffers(const nlohmann::json& buffers, const GlbChunks* glb,
                                   const LoadLimits& limits) {
    std::vector<uint64_t> bufferLengths;
    for (size_t i = 0; i < buffers.size(); ++i) {
        const std::string where = "buffer " + std::to_string(i);
        const auto& b = buffers[i];
        if (!b.is_object())
            throw LoadError(where + " is not an object");
        const uint64_t length = unsignedMember(b, "byteLength", 0, where);
        if (length > limits.maxFileBytes)
            throw LoadError(where + ": byteLength " + std::to_string(length) +
                            " exceeds the limit of " + std::to_string(limits.maxFileBytes));
        if (auto uri = b.find("uri"); uri != b.end()) {
            if (!uri->is_string())
                throw LoadError(where + ": uri is not a string");
            if (const std::string why = uriRefusal(*uri); !why.empty())
                throw LoadError(where + ": refusing uri '" + uri->get<std::string>() + "': " + why);
        } else if (i == 0 && glb) {
            if (!glb->hasBin)
                throw LoadError(where + " refers to the GLB BIN chunk, but the file has none");
            if (length > glb->bin.size())
                throw LoadError(where + ": byteLength " + std::to_string(length) +
                                " exceeds the GLB BIN chunk (" + std::to_string(glb->bin.size()) +
                                " bytes)");
        }
        // Any other buffer without a uri has no data (e.g. an EXT_meshopt_compression
        // fallback); the spec allows it, and it is an error only if something reads it.
        bufferLengths.push_back(length);
    }
    return bufferLengths;
}

// Each bufferView inside its buffer, with a byteStride glTF allows.
void checkBufferViews(const nlohmann::json& views, const std::vector<uint64_t>& bufferLengths) {
    for (size_t i = 0; i < views.size(); ++i) {
        const std::string where = "bufferView " + std::to_string(i);
        const auto& v = views[i];
        if (!v.is_object())
            throw LoadError(where + " is not an object");
        const uint64_t buffer = unsignedMember(v, "buffer", UINT64_MAX, where);
        if (buffer >= bufferLengths.size())
            throw LoadError(where + ": buffer " +
                            (buffer == UINT64_MAX ? std::string("is missing")
                                                  : std::to_string(buffer) + " does not exist"));
        const uint64_t offset = unsignedMember(v, "byteOffset", 0, where);
        const uint64_t length = unsignedMember(v, "byteLength", 0, where);
        if (offset > bufferLengths[buffer] || length > bufferLengths[buffer] - offset)
            throw LoadError(where + ": byteOffset+byteLength (" + std::to_string(offset + length) +
                            ") exceeds buffer " + std::to_string(buffer) + " (" +
                            std::to_string(bufferLengths[buffer]) + " bytes)");
        const uint64_t stride = unsignedMember(v, "byteStride", 0, where);
        if (v.contains("byteStride") && (stride < 4 || stride > 252))
            throw LoadError(where + ": byteStride " + std::to_string(stride) +
                            " is outside 4..252");
        if (stride % 4 != 0)
            throw LoadError(where + ": byteStride " + std::to_string(stride) +
                            " is not a multiple of 4");
    }
}

// Each accessor's count within the limit (before anything is allocated for it). An unknown
// type or componentType is a warning, as the validator has it (VALUE_NOT_IN_LIST): such an
// accessor is an error only if something reads it (AccessorReader).
void checkAccessors(const nlohmann::json& accessors, const LoadLimits& limits,
                    std::vector<std::string>& warnings) {
    for (size_t i = 0; i < accessors.size(); ++i) {
        const std::string where = "accessor " + std::to_string(i);
        const auto& a = accessors[i];
        if (!a.is_object())
            throw LoadError(where + " is not an object");
        const uint64_t count = unsignedMember(a, "count", 0, where);
        if (count > limits.maxAccessorElements)
            throw LoadError(where + ": count " + std::to_string(count) + " exceeds the limit of " +
                            std::to_string(limits.maxAccessorElements));
        if (const auto type = a.find("type");
            type != a.end() && type->is_string() && !gltf::isAccessorType(type->get<std::string>()))
            warnings.push_back(where + ": unknown type '" + type->get<std::string>() +
                               "' (ignored while nothing reads the accessor)");
        if (const auto type = a.find("componentType"); type != a.end() &&
                                                       type->is_number_integer() &&
                                                       !gltf::isComponentType(type->get<int64_t>()))
            warnings.push_back(where + ": unknown componentType " +
                               std::to_string(type->get<int64_t>()) +
                               " (ignored while nothing reads the accessor)");
    }
}

// Each image's uri allowed and its bufferView in range.
void checkImages(const nlohmann::json& images, size_t viewCount) {
    for (size_t i = 0; i < images.size(); ++i) {
        const std::string where = "image " + std::to_string(i);
        const auto& img = images[i];
        if (!img.is_object())
            throw LoadError(where + " is not an object");
        if (auto uri = img.find("uri"); uri != img.end()) {
            if (!uri->is_string())
                throw LoadError(where + ": uri is not a string");
            if (const std::string why = uriRefusal(*uri); !why.empty())
                throw LoadError(where + ": refusing uri '" + uri->get<std::string>() + "': " + why);
        }
        const uint64_t view = unsignedMember(img, "bufferView", UINT64_MAX, where);
        if (view != UINT64_MAX && view >= viewCount)
            throw LoadError(where + ": bufferView " + std::to_string(view) + " does not exist");
    }
}

} // namespace

nlohmann::json precheckJson(std::string_view text, const GlbChunks* glb, const LoadLimits& limits,
                            std::vector<std::string>& warnings) {
    nlohmann::json doc = parseJson(text);
    integralFloatsToIntegers(doc);
    checkAssetAndExtensions(doc, warnings);
    const auto& nodes = topArray(doc, "nodes");
    if (nodes.size() > limits.maxNodes)
        throw LoadError(std::to_string(nodes.size()) + " nodes exceed the limit of " +
                        std::to_string(limits.maxNodes));
    const std::vector<uint64_t> bufferLengths = checkBuffers(topArray(doc, "buffers"), glb, limits);
    const auto& views = topArray(doc, "bufferViews");
    checkBufferViews(views, bufferLengths);
    checkAccessors(topArray(doc, "accessors"), limits, warnings);
    checkImages(topArray(doc, "images"), views.size());
    return doc;
}

} // namespace penumbra
