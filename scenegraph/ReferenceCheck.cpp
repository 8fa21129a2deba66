#include "ReferenceCheck.h"

#include "LoadError.h"

#include <string>

namespace penumbra {
namespace {

using json = nlohmann::json;

class Checker {
public:
    explicit Checker(const json& doc) : mDoc(doc) {}

    void run() {
        if (mDoc.contains("scene"))
            ref(mDoc["scene"], "scenes", "scene", "the default scene");
        each("scenes", "scene",
             [&](const json& s, const std::string& w) { list(s, "nodes", "nodes", "node", w); });
        each("nodes", "node", [&](const json& n, const std::string& w) {
            member(n, "mesh", "meshes", "mesh", w);
            member(n, "skin", "skins", "skin", w);
            member(n, "camera", "cameras", "camera", w);
            list(n, "children", "nodes", "child", w);
        });
        each("meshes", "mesh", [&](const json& m, const std::string& w) {
            const json& prims = field(m, "primitives");
            for (size_t p = 0; p < prims.size(); ++p) {
                const std::string wp = w + " primitive " + std::to_string(p);
                const json& prim = prims[p];
                for (const auto& [name, index] : field(prim, "attributes").items())
                    ref(index, "accessors", "accessor", wp + " " + name);
                member(prim, "indices", "accessors", "accessor", wp + " indices");
                member(prim, "material", "materials", "material", wp);
                const json& targets = field(prim, "targets");
                for (size_t t = 0; t < targets.size(); ++t)
                    for (const auto& [name, index] : targets[t].items())
                        ref(index, "accessors", "accessor",
                            wp + " target " + std::to_string(t) + " " + name);
            }
        });
        each("materials", "material", [&](const json& m, const std::string& w) {
            const json& pbr = field(m, "pbrMetallicRoughness");
            for (const char* slot : {"baseColorTexture", "metallicRoughnessTexture"})
                member(field(pbr, slot), "index", "textures", "texture", w + " " + slot);
            for (const char* slot : {"normalTexture", "occlusionTexture", "emissiveTexture"})
                member(field(m, slot), "index", "textures", "texture", w + " " + slot);
        });
        each("textures", "texture", [&](const json& t, const std::string& w) {
            member(t, "sampler", "samplers", "sampler", w);
            member(t, "source", "images", "source image", w);
            for (const char* ext : {"EXT_texture_avif", "EXT_texture_webp"})
                member(field(field(t, "extensions"), ext), "source", "images", "source image",
                       w + " " + ext);
        });
        each("images", "image", [&](const json& i, const std::string& w) {
            member(i, "bufferView", "bufferViews", "bufferView", w);
        });
        each("bufferViews", "bufferView", [&](const json& v, const std::string& w) {
            member(v, "buffer", "buffers", "buffer", w);
        });
        each("accessors", "accessor", [&](const json& a, const std::string& w) {
            member(a, "bufferView", "bufferViews", "bufferView", w);
            const json& sparse = field(a, "sparse");
            member(field(sparse, "indices"), "bufferView", "bufferViews", "bufferView",
                   w + " sparse indices");
            member(field(sparse, "values"), "bufferView", "bufferViews", "bufferView",
                   w + " sparse values");
        });
        each("skins", "skin", [&](const json& s, const std::string& w) {
            member(s, "inverseBindMatrices", "accessors", "accessor", w + " inverseBindMatrices");
            member(s, "skeleton", "nodes", "node", w + " skeleton");
            list(s, "joints", "nodes", "joint", w);
        });
        each("animations", "animation", [&](const json& a, const std::string& w) {
            const json& samplers = field(a, "samplers");
            for (size_t s = 0; s < samplers.size(); ++s) {
                const std::string ws = w + " sampler " + std::to_string(s);
                member(samplers[s], "input", "accessors", "accessor", ws + " input");
                member(samplers[s], "output", "accessors", "accessor", ws + " output");
            }
            const json& channels = field(a, "channels");
            for (size_t c = 0; c < channels.size(); ++c) {
                const std::string wc = w + " channel " + std::to_string(c);
                if (channels[c].is_object() && channels[c].contains("sampler"))
                    index(channels[c]["sampler"], samplers.size(), "sampler", "samplers", wc);
                member(field(channels[c], "target"), "node", "nodes", "target node", wc);
            }
        });
    }

private:
    // An object's member, or null when it (or the object) is missing.
    static const json& field(const json& object, const char* key) {
        static const json none;
        if (!object.is_object())
            return none;
        const auto it = object.find(key);
        return it == object.end() ? none : *it;
    }

    size_t size(const char* array) const {
        const json& a = field(mDoc, array);
        return a.is_array() ? a.size() : 0;
    }

    template <typename Visit>
    void each(const char* array, const char* kind, Visit visit) const {
        const json& a = field(mDoc, array);
        if (!a.is_array())
            return;
        for (size_t i = 0; i < a.size(); ++i)
            visit(a[i], std::string(kind) + " " + std::to_string(i));
    }

    static void index(const json& value, size_t count, const char* kind, const char* array,
                      const std::string& where) {
        if (!value.is_number_integer() && !value.is_number_unsigned())
            throw LoadError(where + ": " + kind + " index " + value.dump() + " is not an integer");
        if (value.is_number_integer() && value.get<int64_t>() < 0)
            throw LoadError(where + ": " + kind + " " + value.dump() + " is negative");
        if (value.get<uint64_t>() >= count)
            throw LoadError(where + ": " + kind + " " + value.dump() + " does not exist (" +
                            std::to_string(count) + " " + array + ")");
    }

    void ref(const json& value, const char* array, const char* kind,
             const std::string& where) const {
        index(value, size(array), kind, array, where);
    }

    void member(const json& object, const char* key, const char* array, const char* kind,
                const std::string& where) const {
        const json& value = field(object, key);
        if (!value.is_null())
            ref(value, array, kind, where);
    }

    void list(const json& object, const char* key, const char* array, const char* kind,
              const std::string& where) const {
        const json& values = field(object, key);
        if (values.is_array())
            for (const json& v : values)
                ref(v, array, kind, where);
    }

    const json& mDoc;
};

} // namespace

void checkReferences(const nlohmann::json& doc) {
    Checker(doc).run();
}

} // namespace penumbra
