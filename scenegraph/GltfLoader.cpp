#include "GltfLoader.h"

#include "AccessorReader.h"
#include "AssetPath.h"
#include "GlbContainer.h"
#include "GltfPrecheck.h"
#include "ImageDecoder.h"
#include "InstancingImport.h"
#include "LoadError.h"
#include "MeshDecompression.h"
#include "PosedBounds.h"
#include "ReferenceCheck.h"
#include "SkinImport.h"
#include "TangentGenerator.h"
#include "TinygltfInput.h"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/matrix_decompose.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

namespace penumbra {

const std::vector<std::string>& supportedExtensions() {
    static const std::vector<std::string> list = {
        "EXT_mesh_gpu_instancing", "EXT_meshopt_compression",         "KHR_draco_mesh_compression",
        "KHR_lights_punctual",     "KHR_materials_emissive_strength", "KHR_materials_ior",
        "KHR_materials_specular",  "KHR_materials_transmission",      "KHR_materials_unlit",
        "KHR_mesh_quantization",   "KHR_meshopt_compression",         "KHR_texture_transform",
    };
    return list;
}

namespace {

constexpr const char* kCancelledMessage = "loading cancelled";

namespace fs = std::filesystem;

// State shared with tinygltf's callbacks (they receive it as user data).
struct CallbackContext {
    fs::path folder;
    const LoadOptions* options = nullptr;
    std::vector<std::string>* warnings = nullptr;
    TinygltfInput* input = nullptr; // the resources the loader resolved itself
};

std::vector<uint8_t>* servedResource(const std::string& path, const CallbackContext& ctx) {
    const std::string name = resourceName(path, ctx.folder.string());
    const auto it = name.empty() ? ctx.input->served.end() : ctx.input->served.find(name);
    return it == ctx.input->served.end() ? nullptr : &it->second;
}

std::vector<uint8_t> readFile(const fs::path& path, size_t maxBytes) {
    std::error_code ec;
    if (!fs::is_regular_file(path, ec))
        throw LoadError(fs::exists(path, ec) ? "is not a regular file" : "file not found");
    const auto size = fs::file_size(path, ec);
    if (ec)
        throw LoadError("cannot read its size: " + ec.message());
    if (size > maxBytes)
        throw LoadError(std::to_string(size) + " bytes exceed the limit of " +
                        std::to_string(maxBytes));
    std::ifstream in(path, std::ios::binary);
    std::vector<uint8_t> bytes(size);
    if (!in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
        throw LoadError("cannot read the file");
    return bytes;
}

// --- tinygltf callbacks: every external file goes through these ---------------------------

bool fileExists(const std::string& path, void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    if (servedResource(path, *ctx))
        return true;
    std::error_code ec;
    return fs::is_regular_file(path, ec) && isInsideFolder(path, ctx->folder);
}

std::string expandFilePath(const std::string& path, void*) {
    return path; // no "~" or environment expansion: a URI names a file in the asset folder
}

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                   void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    if (auto* served = servedResource(path, *ctx)) {
        // tinygltf reads each resource once: hand the bytes over instead of copying them.
        *out = std::move(*served);
        return true;
    }
    if (!isInsideFolder(path, ctx->folder)) {
        *err = "refusing to read outside the asset folder " + ctx->folder.string();
        return false;
    }
    try {
        *out = readFile(path, ctx->options->limits.maxFileBytes);
        return true;
    } catch (const LoadError& e) {
        *err = e.what();
        return false;
    }
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
    *err = "the loader never writes files";
    return false;
}

// Decodes with OpenImageIO instead of tinygltf's stb_image. A failed decode is a warning: the
// model still loads and the slot renders as if it had no texture.
bool loadImageData(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                   const unsigned char* bytes, int size, void* user) {
    const auto* ctx = static_cast<CallbackContext*>(user);
    if (LoadProgress* progress = ctx->options->progress) {
        // Not thrown through tinygltf: loadFromBytes() turns the failed parse into the error.
        if (progress->cancelRequested())
            return false;
        progress->step();
    }
    if (index >= 0 && size_t(index) < ctx->input->imageError.size() &&
        !ctx->input->imageError[size_t(index)].empty()) {
        ctx->warnings->push_back("image " + std::to_string(index) + ": " +
                                 ctx->input->imageError[size_t(index)] + "; drawn without it");
        return true;
    }
    const DecodedImage decoded =
        decodeImage(bytes, size_t(std::max(size, 0)), ctx->options->limits.maxImagePixels,
                    !ctx->options->decodeImages);
    if (!decoded.error.empty()) {
        const std::string source = image->uri.empty() ? ""
                                   : !resourceName(image->uri, "").empty()
                                       ? " (data URI)"
                                       : " (" + image->uri + ")";
        ctx->warnings->push_back("image " + std::to_string(index) + source + ": " + decoded.error +
                                 "; drawn without it");
        return true;
    }
    image->width = decoded.width;
    image->height = decoded.height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = 5121; // unsigned byte
    image->image = decoded.rgba;
    return true;
}

// --- conversion from tinygltf's model to ours ---------------------------------------------

std::string indexed(const char* kind, size_t i) {
    return std::string(kind) + " " + std::to_string(i);
}

const tinygltf::Value* extensionValue(const tinygltf::ExtensionMap& map, const char* name) {
    const auto it = map.find(name);
    return it == map.end() ? nullptr : &it->second;
}

double numberOr(const tinygltf::Value& object, const char* key, double fallback) {
    if (!object.IsObject() || !object.Has(key))
        return fallback;
    const tinygltf::Value& v = object.Get(key);
    return v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : fallback;
}

// One more item of the current stage; a cancelled load stops here.
void stepProgress(const LoadOptions& options) {
    if (!options.progress)
        return;
    if (options.progress->cancelRequested())
        throw LoadError(kCancelledMessage);
    options.progress->step();
}

class Importer {
public:
    Importer(const tinygltf::Model& model, const LoadOptions& options,
             std::vector<std::string>& warnings)
        : mModel(model), mOptions(options), mWarnings(warnings), mAccessors(model, options.limits) {
    }

    Scene run() {
        importImages();
        importTextures();
        importMaterials();
        if (mOptions.progress)
            mOptions.progress->begin(LoadStage::BuildingMeshes, mModel.meshes.size());
        importMeshes();
        if (mOptions.progress)
            mOptions.progress->begin(LoadStage::Finishing, 0);
        importCameras();
        importLights();
        importNodes();
        importAnimations();
        importScenes();
        mScene.skins = importSkins(mModel, mAccessors, mScene.nodeCount());
        checkSkinnedMeshes(mScene);
        const std::string problem = mScene.finalize();
        if (!problem.empty())
            throw LoadError(problem);
        if (mModel.defaultScene >= 0) {
            if (size_t(mModel.defaultScene) >= mScene.sceneRoots.size())
                throw LoadError("scene " + std::to_string(mModel.defaultScene) +
                                " (the default) does not exist");
            mScene.setActiveScene(size_t(mModel.defaultScene));
        }
        return std::move(mScene);
    }

private:
    void importImages() {
        for (size_t i = 0; i < mModel.images.size(); ++i) {
            const auto& src = mModel.images[i];
            Image img;
            img.name = src.name;
            img.source = src.bufferView >= 0 ? "bufferView " + std::to_string(src.bufferView)
                         : src.uri.rfind("data:", 0) == 0 ? "data URI"
                                                          : src.uri;
            img.width = src.width > 0 ? src.width : 0;
            img.height = src.height > 0 ? src.height : 0;
            if (src.component == 4 && src.bits == 8 &&
                src.image.size() == size_t(img.width) * size_t(img.height) * 4)
                img.pixels = src.image;
            mScene.images.push_back(std::move(img));
        }
    }

    void importTextures() {
        for (size_t i = 0; i < mModel.textures.size(); ++i) {
            const auto& src = mModel.textures[i];
            const std::string where = indexed("texture", i);
            Texture tex;
            tex.name = src.name;
            if (src.source >= 0) {
                if (size_t(src.source) >= mScene.images.size())
                    throw LoadError(where + ": source image " + std::to_string(src.source) +
                                    " does not exist (" + std::to_string(mScene.images.size()) +
                                    " images)");
                tex.image = ImageId{uint32_t(src.source)};
            } else {
                mWarnings.push_back(where + " has no image it can use; drawn without it");
            }
            if (src.sampler >= 0) {
                if (size_t(src.sampler) >= mModel.samplers.size())
                    throw LoadError(where + ": sampler " + std::to_string(src.sampler) +
                                    " does not exist");
                tex.sampler = convertSampler(mModel.samplers[size_t(src.sampler)]);
            }
            mScene.textures.push_back(std::move(tex));
        }
    }

    static Sampler convertSampler(const tinygltf::Sampler& s) {
        Sampler out;
        out.magFilter = s.magFilter == 9728 ? Filter::Nearest : Filter::Linear;
        switch (s.minFilter) {
        case 9728:
            out = {out.magFilter, Filter::Nearest, MipFilter::None};
            break;
        case 9729:
            out = {out.magFilter, Filter::Linear, MipFilter::None};
            break;
        case 9984:
            out = {out.magFilter, Filter::Nearest, MipFilter::Nearest};
            break;
        case 9985:
            out = {out.magFilter, Filter::Linear, MipFilter::Nearest};
            break;
        case 9986:
            out = {out.magFilter, Filter::Nearest, MipFilter::Linear};
            break;
        default:
            out = {out.magFilter, Filter::Linear, MipFilter::Linear};
            break;
        }
        auto wrap = [](int w) {
            return w == 33071   ? Wrap::ClampToEdge
                   : w == 33648 ? Wrap::MirroredRepeat
                                : Wrap::Repeat;
        };
        out.wrapS = wrap(s.wrapS);
        out.wrapT = wrap(s.wrapT);
        return out;
    }

    TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                          float scale, const std::string& where) {
        TextureRef ref;
        if (index < 0)
            return ref;
        if (size_t(index) >= mScene.textures.size())
            throw LoadError(where + ": texture " + std::to_string(index) + " does not exist (" +
                            std::to_string(mScene.textures.size()) + " textures)");
        ref.texture = TextureId{uint32_t(index)};
        ref.scale = scale;
        int set = std::max(texCoord, 0);
        if (const auto* t = extensionValue(extensions, "KHR_texture_transform")) {
            if (t->Has("offset") && t->Get("offset").ArrayLen() == 2)
                ref.transform.offset = {float(t->Get("offset").Get(0).GetNumberAsDouble()),
                                        float(t->Get("offset").Get(1).GetNumberAsDouble())};
            if (t->Has("scale") && t->Get("scale").ArrayLen() == 2)
                ref.transform.scale = {float(t->Get("scale").Get(0).GetNumberAsDouble()),
                                       float(t->Get("scale").Get(1).GetNumberAsDouble())};
            ref.transform.rotation = float(numberOr(*t, "rotation", 0.0));
            set = int(numberOr(*t, "texCoord", set));
        }
        if (set > 1) {
            mWarnings.push_back(where + ": TEXCOORD_" + std::to_string(set) +
                                " is not supported (only sets 0 and 1); using TEXCOORD_0");
            set = 0;
        }
        ref.texCoord = uint32_t(set);
        return ref;
    }

    void importMaterials() {
        for (size_t i = 0; i < mModel.materials.size(); ++i) {
            const auto& src = mModel.materials[i];
            const std::string where = indexed("material", i);
            const auto& pbr = src.pbrMetallicRoughness;
            Material m;
            m.name = src.name;
            if (pbr.baseColorFactor.size() == 4)
                m.baseColorFactor = {pbr.baseColorFactor[0], pbr.baseColorFactor[1],
                                     pbr.baseColorFactor[2], pbr.baseColorFactor[3]};
            m.metallicFactor = float(pbr.metallicFactor);
            m.roughnessFactor = float(pbr.roughnessFactor);
            m.baseColorTexture =
                textureRef(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                           pbr.baseColorTexture.extensions, 1.0f, where + " baseColorTexture");
            m.metallicRoughnessTexture = textureRef(
                pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                pbr.metallicRoughnessTexture.extensions, 1.0f, where + " metallicRoughnessTexture");
            m.normalTexture = textureRef(src.normalTexture.index, src.normalTexture.texCoord,
                                         src.normalTexture.extensions,
                                         float(src.normalTexture.scale), where + " normalTexture");
            m.occlusionTexture =
                textureRef(src.occlusionTexture.index, src.occlusionTexture.texCoord,
                           src.occlusionTexture.extensions, float(src.occlusionTexture.strength),
                           where + " occlusionTexture");
            m.emissiveTexture =
                textureRef(src.emissiveTexture.index, src.emissiveTexture.texCoord,
                           src.emissiveTexture.extensions, 1.0f, where + " emissiveTexture");
            if (src.emissiveFactor.size() == 3)
                m.emissiveFactor = {src.emissiveFactor[0], src.emissiveFactor[1],
                                    src.emissiveFactor[2]};
            if (const auto* e = extensionValue(src.extensions, "KHR_materials_emissive_strength"))
                m.emissiveStrength = float(numberOr(*e, "emissiveStrength", 1.0));
            m.unlit = extensionValue(src.extensions, "KHR_materials_unlit") != nullptr;
            importSpecular(src.extensions, m, where);
            if (src.alphaMode == "MASK")
                m.alphaMode = AlphaMode::Mask;
            else if (src.alphaMode == "BLEND")
                m.alphaMode = AlphaMode::Blend;
            else if (!src.alphaMode.empty() && src.alphaMode != "OPAQUE")
                mWarnings.push_back(where + ": unknown alphaMode '" + src.alphaMode +
                                    "', using OPAQUE");
            m.alphaCutoff = float(src.alphaCutoff);
            m.doubleSided = src.doubleSided;
            markColorSpace(m.baseColorTexture, ColorSpace::Srgb);
            markColorSpace(m.emissiveTexture, ColorSpace::Srgb);
            markColorSpace(m.metallicRoughnessTexture, ColorSpace::Linear);
            markColorSpace(m.normalTexture, ColorSpace::Linear);
            markColorSpace(m.occlusionTexture, ColorSpace::Linear);
            markColorSpace(m.specularTexture, ColorSpace::Linear);
            markColorSpace(m.specularColorTexture, ColorSpace::Srgb);
            mScene.materials.push_back(std::move(m));
        }
    }

    // KHR_materials_ior and KHR_materials_specular's factors and textures (they set the
    // dielectric F0 that PhongMapping and phong.frag turn into the specular colour) and
    // KHR_materials_transmission's factor (it weights the diffuse term).
    void importSpecular(const tinygltf::ExtensionMap& extensions, Material& m,
                        const std::string& where) {
        if (const auto* e = extensionValue(extensions, "KHR_materials_ior")) {
            const double ior = numberOr(*e, "ior", 1.5);
            // The extension allows 0 (a special "no refraction" value) or ior >= 1.
            if (!std::isfinite(ior) || (ior != 0.0 && ior < 1.0)) {
                mWarnings.push_back(where + ": KHR_materials_ior ior " + std::to_string(ior) +
                                    " is not 0 or >= 1; using 1.5");
            } else {
                m.ior = float(ior);
            }
        }
        if (const auto* t = extensionValue(extensions, "KHR_materials_transmission")) {
            m.transmission = std::clamp(float(numberOr(*t, "transmissionFactor", 0.0)), 0.0f, 1.0f);
            if (m.transmission > 0.0f)
                mWarnings.push_back(where +
                                    ": KHR_materials_transmission only removes the diffuse "
                                    "term (transmitted light is not reflected diffusely); what "
                                    "lies behind is not seen through it" +
                                    (t->Has("transmissionTexture")
                                         ? std::string(", and its transmissionTexture is not "
                                                       "sampled")
                                         : std::string()));
        }
        const auto* e = extensionValue(extensions, "KHR_materials_specular");
        if (!e)
            return;
        m.specularFactor = std::clamp(float(numberOr(*e, "specularFactor", 1.0)), 0.0f, 1.0f);
        if (e->Has("specularColorFactor") && e->Get("specularColorFactor").ArrayLen() == 3) {
            const auto& c = e->Get("specularColorFactor");
            m.specularColorFactor = glm::max(glm::vec3(float(c.Get(0).GetNumberAsDouble()),
                                                       float(c.Get(1).GetNumberAsDouble()),
                                                       float(c.Get(2).GetNumberAsDouble())),
                                             glm::vec3(0.0f));
        }
        m.specularTexture = extensionTextureRef(*e, "specularTexture", where);
        m.specularColorTexture = extensionTextureRef(*e, "specularColorTexture", where);
    }

    // A textureInfo inside an extension's JSON (index, texCoord, its own extensions such as
    // KHR_texture_transform); no such member: an empty slot.
    TextureRef extensionTextureRef(const tinygltf::Value& extension, const char* member,
                                   const std::string& where) {
        if (!extension.Has(member) || !extension.Get(member).IsObject())
            return {};
        const tinygltf::Value& info = extension.Get(member);
        const std::string at = where + " " + member;
        const double index = numberOr(info, "index", -1.0);
        if (!(index >= 0.0 && index == std::floor(index) && index < 2147483647.0))
            throw LoadError(at + ": index " + std::to_string(index) + " is not a texture index");
        tinygltf::ExtensionMap extensions;
        if (info.Has("extensions") && info.Get("extensions").IsObject()) {
            const tinygltf::Value& all = info.Get("extensions");
            for (const std::string& key : all.Keys())
                extensions.emplace(key, all.Get(key));
        }
        return textureRef(int(index), int(numberOr(info, "texCoord", 0.0)), extensions, 1.0f, at);
    }

    // Base colour and emissive images are sRGB, data images linear (glTF 2.0, 3.9.2); an
    // image used both ways is marked Mixed so the renderer can make two views of it.
    void markColorSpace(const TextureRef& ref, ColorSpace space) {
        if (!ref.valid())
            return;
        const ImageId id = mScene.textures[ref.texture.index()].image;
        if (!id.valid())
            return;
        auto& seen = mImageUse.try_emplace(id.value, space).first->second;
        if (seen != space)
            seen = ColorSpace::Mixed;
        mScene.images[id.index()].colorSpace = seen;
    }

    static PrimitiveMode convertMode(int mode) {
        switch (mode) {
        case 0:
            return PrimitiveMode::Points;
        case 1:
            return PrimitiveMode::Lines;
        case 2:
            return PrimitiveMode::LineLoop;
        case 3:
            return PrimitiveMode::LineStrip;
        default:
            return PrimitiveMode::Triangles;
        }
    }

    template <typename Vec>
    std::vector<Vec> readVectors(int accessor, const std::string& where) {
        constexpr int n = Vec::length();
        const std::vector<float> flat = mAccessors.readFloats(accessor, n, where);
        std::vector<Vec> out(flat.size() / n);
        for (size_t i = 0; i < out.size(); ++i)
            for (int c = 0; c < n; ++c)
                out[i][c] = flat[i * n + size_t(c)];
        return out;
    }

    template <typename Vec>
    std::vector<Vec> readAttribute(const std::map<std::string, int>& attributes, const char* name,
                                   size_t vertexCount, const std::string& where) {
        const auto it = attributes.find(name);
        if (it == attributes.end())
            return {};
        const std::string w = where + " " + name;
        std::vector<Vec> values = readVectors<Vec>(it->second, w);
        if (values.size() != vertexCount)
            throw LoadError(w + ": " + std::to_string(values.size()) +
                            " elements, but POSITION has " + std::to_string(vertexCount));
        return values;
    }

    std::optional<Primitive> importPrimitive(const tinygltf::Primitive& src,
                                             const std::string& where) {
        Primitive p;
        const auto pos = src.attributes.find("POSITION");
        if (pos == src.attributes.end()) {
            mWarnings.push_back(where + " has no POSITION and is skipped");
            return std::nullopt;
        }
        p.positions = readVectors<glm::vec3>(pos->second, where + " POSITION");
        for (size_t v = 0; v < p.positions.size(); ++v)
            if (!std::isfinite(p.positions[v].x) || !std::isfinite(p.positions[v].y) ||
                !std::isfinite(p.positions[v].z))
                throw LoadError(where + " POSITION: vertex " + std::to_string(v) +
                                " is not finite");
        mAccessors.checkDeclaredBounds(
            pos->second, {&p.positions.data()->x, p.positions.size() * 3}, where + " POSITION");
        const size_t n = p.positions.size();
        p.normals = readAttribute<glm::vec3>(src.attributes, "NORMAL", n, where);
        p.tangents = readAttribute<glm::vec4>(src.attributes, "TANGENT", n, where);
        p.texcoords[0] = readAttribute<glm::vec2>(src.attributes, "TEXCOORD_0", n, where);
        p.texcoords[1] = readAttribute<glm::vec2>(src.attributes, "TEXCOORD_1", n, where);
        if (const auto c = src.attributes.find("COLOR_0"); c != src.attributes.end()) {
            if (mAccessors.components(c->second, where + " COLOR_0") == 3) {
                for (const auto& rgb :
                     readAttribute<glm::vec3>(src.attributes, "COLOR_0", n, where))
                    p.colors.emplace_back(rgb, 1.0f);
            } else {
                p.colors = readAttribute<glm::vec4>(src.attributes, "COLOR_0", n, where);
            }
        }

        importSkinAttributes(mModel, src, mAccessors, p, where);

        if (src.indices >= 0) {
            p.indices = mAccessors.readIndices(src.indices, where);
            for (size_t i = 0; i < p.indices.size(); ++i)
                if (p.indices[i] >= n)
                    throw LoadError(where + ": index " + std::to_string(p.indices[i]) +
                                    " (element " + std::to_string(i) + ") >= vertex count " +
                                    std::to_string(n));
        }
        if (src.material >= 0) {
            if (size_t(src.material) >= mScene.materials.size())
                throw LoadError(where + ": material " + std::to_string(src.material) +
                                " does not exist (" + std::to_string(mScene.materials.size()) +
                                " materials)");
            p.material = MaterialId{uint32_t(src.material)};
        }
        p.mode = convertMode(src.mode);
        if (src.mode == 5 || src.mode == 6)
            expandStripOrFan(p, src.mode == 5);
        if (p.mode == PrimitiveMode::Triangles && p.elementCount() % 3 != 0) {
            mWarnings.push_back(where + ": " + std::to_string(p.elementCount()) +
                                " elements is not a multiple of 3; the rest is dropped");
            if (p.indices.empty())
                for (size_t i = 0; i < n - n % 3; ++i)
                    p.indices.push_back(uint32_t(i));
            p.indices.resize(p.indices.size() - p.indices.size() % 3);
        }

        for (size_t t = 0; t < src.targets.size(); ++t) {
            const std::string w = where + " target " + std::to_string(t);
            MorphTarget target;
            target.positions = readAttribute<glm::vec3>(src.targets[t], "POSITION", n, w);
            target.normals = readAttribute<glm::vec3>(src.targets[t], "NORMAL", n, w);
            target.tangents = readAttribute<glm::vec3>(src.targets[t], "TANGENT", n, w);
            p.targets.push_back(std::move(target));
        }

        const auto& accessor = mModel.accessors[size_t(pos->second)];
        if (accessor.minValues.size() == 3 && accessor.maxValues.size() == 3) {
            p.bounds.min = {accessor.minValues[0], accessor.minValues[1], accessor.minValues[2]};
            p.bounds.max = {accessor.maxValues[0], accessor.maxValues[1], accessor.maxValues[2]};
        } else {
            for (const auto& v : p.positions)
                p.bounds.extend(glm::dvec3(v));
        }
        if (p.normals.empty() && p.mode == PrimitiveMode::Triangles)
            generateFlatNormals(p);
        if (p.tangents.empty() && p.material.valid()) {
            const TextureRef& normalMap = mScene.materials[p.material.index()].normalTexture;
            if (normalMap.valid()) {
                generateTangents(p, normalMap.texCoord);
                p.tangentsGenerated = !p.tangents.empty();
            }
        }
        computeDeformationBounds(p);
        return p;
    }

    // Strips and fans become triangle lists so the renderer and the counts see one layout.
    // Strips alternate winding so every triangle keeps the strip's orientation.
    static void expandStripOrFan(Primitive& p, bool strip) {
        std::vector<uint32_t> order = p.indices;
        if (order.empty())
            for (size_t i = 0; i < p.positions.size(); ++i)
                order.push_back(uint32_t(i));
        std::vector<uint32_t> list;
        for (size_t i = 2; i < order.size(); ++i) {
            if (strip && i % 2 == 1)
                list.insert(list.end(), {order[i - 1], order[i - 2], order[i]});
            else if (strip)
                list.insert(list.end(), {order[i - 2], order[i - 1], order[i]});
            else
                list.insert(list.end(), {order[0], order[i - 1], order[i]});
        }
        p.indices = std::move(list);
        p.mode = PrimitiveMode::Triangles;
    }

    // glTF 2.0, 3.7.2.1: "When normals are not specified, client implementations MUST
    // calculate flat normals". Flat means one normal per face, so shared vertices are split.
    static void generateFlatNormals(Primitive& p) {
        if (!p.indices.empty()) {
            auto expand = [&](auto& values) {
                if (values.empty())
                    return;
                std::remove_reference_t<decltype(values)> out;
                out.reserve(p.indices.size());
                for (uint32_t i : p.indices)
                    out.push_back(values[i]);
                values = std::move(out);
            };
            expand(p.positions);
            expand(p.tangents);
            expand(p.texcoords[0]);
            expand(p.texcoords[1]);
            expand(p.colors);
            if (p.influenceSets > 0) { // influenceSets entries per vertex
                std::vector<SkinInfluence> out;
                out.reserve(p.indices.size() * p.influenceSets);
                for (uint32_t i : p.indices)
                    for (uint32_t s = 0; s < p.influenceSets; ++s)
                        out.push_back(p.influences[size_t(i) * p.influenceSets + s]);
                p.influences = std::move(out);
            }
            for (auto& t : p.targets) {
                expand(t.positions);
                expand(t.normals);
                expand(t.tangents);
            }
            p.indices.clear();
        }
        p.normals.resize(p.positions.size());
        for (size_t i = 0; i + 2 < p.positions.size(); i += 3) {
            const glm::vec3 e1 = p.positions[i + 1] - p.positions[i];
            const glm::vec3 e2 = p.positions[i + 2] - p.positions[i];
            const glm::vec3 c = glm::cross(e1, e2);
            const float len = glm::length(c);
            const glm::vec3 normal = len > 0.0f ? c / len : glm::vec3(0.0f, 0.0f, 1.0f);
            p.normals[i] = p.normals[i + 1] = p.normals[i + 2] = normal;
        }
        p.normalsGenerated = true;
    }

    void importMeshes() {
        for (size_t m = 0; m < mModel.meshes.size(); ++m) {
            stepProgress(mOptions);
            const auto& src = mModel.meshes[m];
            Mesh mesh;
            mesh.name = src.name;
            mesh.weights.assign(src.weights.begin(), src.weights.end());
            for (size_t p = 0; p < src.primitives.size(); ++p) {
                auto prim = importPrimitive(src.primitives[p],
                                            indexed("mesh", m) + " primitive " + std::to_string(p));
                if (prim) {
                    mesh.bounds.extend(prim->bounds);
                    mesh.primitives.push_back(std::move(*prim));
                }
            }
            mScene.meshes.push_back(std::move(mesh));
        }
    }

    void importCameras() {
        for (size_t i = 0; i < mModel.cameras.size(); ++i) {
            const auto& src = mModel.cameras[i];
            const std::string where = indexed("camera", i);
            Camera cam;
            cam.name = src.name;
            if (src.type == "orthographic") {
                cam.type = Camera::Type::Orthographic;
                cam.xmag = src.orthographic.xmag;
                cam.ymag = src.orthographic.ymag;
                cam.znear = src.orthographic.znear;
                cam.zfar = src.orthographic.zfar;
                if (!(cam.zfar > cam.znear) || cam.znear < 0.0)
                    throw LoadError(where + ": orthographic znear " + std::to_string(cam.znear) +
                                    " / zfar " + std::to_string(cam.zfar) + " are invalid");
                if (cam.xmag == 0.0 || cam.ymag == 0.0)
                    throw LoadError(where + ": xmag and ymag must not be zero");
            } else if (src.type == "perspective") {
                cam.yfov = src.perspective.yfov;
                cam.aspectRatio = src.perspective.aspectRatio;
                cam.znear = src.perspective.znear;
                if (src.perspective.zfar > 0.0)
                    cam.zfar = src.perspective.zfar;
                if (!(cam.yfov > 0.0 && cam.yfov < std::numbers::pi))
                    throw LoadError(where + ": yfov " + std::to_string(cam.yfov) +
                                    " is outside (0, pi)");
                if (!(cam.znear > 0.0) || !(cam.zfar > cam.znear))
                    throw LoadError(where + ": znear " + std::to_string(cam.znear) + " / zfar " +
                                    std::to_string(cam.zfar) + " are invalid");
            } else {
                throw LoadError(where + ": unknown type '" + src.type + "'");
            }
            mScene.cameras.push_back(cam);
        }
    }

    void importLights() {
        for (size_t i = 0; i < mModel.lights.size(); ++i) {
            const auto& src = mModel.lights[i];
            const std::string where = indexed("light", i);
            Light light;
            light.name = src.name;
            if (src.type == "directional")
                light.type = LightType::Directional;
            else if (src.type == "point")
                light.type = LightType::Point;
            else if (src.type == "spot")
                light.type = LightType::Spot;
            else
                throw LoadError(where + ": unknown type '" + src.type + "'");
            if (src.color.size() == 3)
                light.color = {src.color[0], src.color[1], src.color[2]};
            light.intensity = float(src.intensity);
            light.range = float(src.range);
            light.innerConeAngle = float(src.spot.innerConeAngle);
            light.outerConeAngle = float(src.spot.outerConeAngle);
            if (!std::isfinite(light.intensity) || light.intensity < 0.0f)
                throw LoadError(where + ": intensity " + std::to_string(src.intensity) +
                                " is not a finite non-negative number");
            if (light.type == LightType::Spot &&
                !(light.innerConeAngle >= 0.0f && light.innerConeAngle <= light.outerConeAngle &&
                  light.outerConeAngle <= std::numbers::pi_v<float> / 2 + 1e-6f))
                throw LoadError(where + ": spot cone angles inner " +
                                std::to_string(light.innerConeAngle) + " / outer " +
                                std::to_string(light.outerConeAngle) +
                                " must satisfy 0 <= inner <= outer <= pi/2");
            mScene.lights.push_back(light);
        }
    }

    static bool allFinite(const std::vector<double>& values) {
        return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
    }

    void importNodes() {
        const size_t count = mModel.nodes.size();
        for (size_t i = 0; i < count; ++i) {
            const auto& src = mModel.nodes[i];
            const std::string where = indexed("node", i);
            Node node;
            node.name = src.name;
            if (src.matrix.size() == 16) {
                if (!allFinite(src.matrix))
                    throw LoadError(where + ": matrix has a non-finite value");
                glm::dmat4 m;
                for (int c = 0; c < 16; ++c)
                    m[c / 4][c % 4] = src.matrix[size_t(c)];
                node.matrix = m;
            }
            if (!allFinite(src.translation) || !allFinite(src.rotation) || !allFinite(src.scale))
                throw LoadError(where + ": translation, rotation or scale has a non-finite value");
            if (src.translation.size() == 3)
                node.trs.translation = {src.translation[0], src.translation[1], src.translation[2]};
            if (src.rotation.size() == 4) {
                const glm::dquat q(src.rotation[3], src.rotation[0], src.rotation[1],
                                   src.rotation[2]);
                const double len = glm::length(q);
                if (!(len > 0.0))
                    throw LoadError(where + ": rotation is a zero quaternion");
                node.trs.rotation = q / len; // files often carry rounding off unit length
            }
            if (src.scale.size() == 3)
                node.trs.scale = {src.scale[0], src.scale[1], src.scale[2]};
            auto checkRef = [&](int ref, size_t size, const char* kind) {
                if (ref >= 0 && size_t(ref) >= size)
                    throw LoadError(where + ": " + kind + " " + std::to_string(ref) +
                                    " does not exist (" + std::to_string(size) + ")");
            };
            checkRef(src.mesh, mScene.meshes.size(), "mesh");
            checkRef(src.skin, mModel.skins.size(), "skin");
            if (src.skin >= 0)
                node.skin = SkinId{uint32_t(src.skin)};
            if (src.mesh >= 0)
                node.instances = importInstances(src, mAccessors, where);
            checkRef(src.camera, mScene.cameras.size(), "camera");
            if (src.mesh >= 0)
                node.mesh = MeshId{uint32_t(src.mesh)};
            if (src.camera >= 0)
                node.camera = CameraId{uint32_t(src.camera)};
            if (const auto* ext = extensionValue(src.extensions, "KHR_lights_punctual")) {
                const int light = int(numberOr(*ext, "light", -1));
                checkRef(light, mScene.lights.size(), "light");
                if (light >= 0)
                    node.light = LightId{uint32_t(light)};
            }
            node.weights.assign(src.weights.begin(), src.weights.end());
            if (node.weights.empty() && node.mesh.valid())
                node.weights = mScene.meshes[node.mesh.index()].weights;
            mScene.addNode(std::move(node));
        }
        for (size_t i = 0; i < count; ++i) {
            for (int child : mModel.nodes[i].children) {
                const std::string where = indexed("node", i);
                if (child < 0 || size_t(child) >= count)
                    throw LoadError(where + ": child " + std::to_string(child) +
                                    " does not exist (" + std::to_string(count) + " nodes)");
                if (size_t(child) == i)
                    throw LoadError(where + " lists itself as a child");
                const NodeId parent = mScene.node(NodeId{uint32_t(child)}).parent;
                if (parent.valid())
                    throw LoadError("node " + std::to_string(child) + " has two parents (node " +
                                    std::to_string(parent.value) + " and node " +
                                    std::to_string(i) + ")");
                mScene.setParent(NodeId{uint32_t(child)}, NodeId{uint32_t(i)});
            }
        }
    }

    void importAnimations() {
        for (size_t a = 0; a < mModel.animations.size(); ++a) {
            const auto& src = mModel.animations[a];
            const std::string where = indexed("animation", a);
            Animation anim;
            anim.name = src.name;
            for (size_t s = 0; s < src.samplers.size(); ++s)
                anim.samplers.push_back(
                    importSampler(src.samplers[s], where + " sampler " + std::to_string(s)));
            for (size_t c = 0; c < src.channels.size(); ++c) {
                const auto& ch = src.channels[c];
                const std::string w = where + " channel " + std::to_string(c);
                if (ch.target_node < 0) {
                    mWarnings.push_back(w + " has no target node and is ignored");
                    continue;
                }
                if (size_t(ch.target_node) >= mScene.nodeCount())
                    throw LoadError(w + ": target node " + std::to_string(ch.target_node) +
                                    " does not exist");
                if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size())
                    throw LoadError(w + ": sampler " + std::to_string(ch.sampler) +
                                    " does not exist");
                AnimationChannel channel;
                channel.node = NodeId{uint32_t(ch.target_node)};
                channel.sampler = uint32_t(ch.sampler);
                uint32_t expected = 0;
                if (ch.target_path == "translation") {
                    channel.path = AnimationPath::Translation, expected = 3;
                } else if (ch.target_path == "rotation") {
                    channel.path = AnimationPath::Rotation, expected = 4;
                } else if (ch.target_path == "scale") {
                    channel.path = AnimationPath::Scale, expected = 3;
                } else if (ch.target_path == "weights") {
                    channel.path = AnimationPath::Weights;
                } else {
                    mWarnings.push_back(w + ": target path '" + ch.target_path +
                                        "' is not supported and is ignored");
                    continue;
                }
                const auto& sampler = anim.samplers[channel.sampler];
                if (expected != 0 && sampler.components != expected)
                    throw LoadError(w + ": " + ch.target_path + " needs " +
                                    std::to_string(expected) + " components per key, sampler has " +
                                    std::to_string(sampler.components));
                if (expected != 0)
                    makeAnimatable(channel.node);
                anim.channels.push_back(channel);
            }
            mScene.animations.push_back(std::move(anim));
        }
    }

    // The spec forbids animating a node that has a matrix; files that do it anyway get their
    // matrix split into TRS so the animation has something to replace.
    void makeAnimatable(NodeId id) {
        const Node& node = mScene.node(id);
        if (!node.matrix)
            return;
        Transform trs;
        glm::dvec3 skew;
        glm::dvec4 perspective;
        glm::decompose(*node.matrix, trs.scale, trs.rotation, trs.translation, skew, perspective);
        mWarnings.push_back("node " + std::to_string(id.value) +
                            " is animated but has a matrix; the matrix is split into TRS");
        mScene.setTransform(id, trs);
    }

    AnimationSampler importSampler(const tinygltf::AnimationSampler& src,
                                   const std::string& where) {
        AnimationSampler s;
        if (src.interpolation == "STEP")
            s.interpolation = Interpolation::Step;
        else if (src.interpolation == "CUBICSPLINE")
            s.interpolation = Interpolation::CubicSpline;
        else if (!src.interpolation.empty() && src.interpolation != "LINEAR")
            throw LoadError(where + ": unknown interpolation '" + src.interpolation + "'");
        s.times = mAccessors.readFloats(src.input, 1, where + " input");
        if (s.times.empty())
            throw LoadError(where + ": input has no keys");
        for (size_t k = 0; k < s.times.size(); ++k) {
            if (!std::isfinite(s.times[k]))
                throw LoadError(where + ": key time " + std::to_string(k) + " is not finite");
            if (k > 0 && !(s.times[k] > s.times[k - 1]))
                throw LoadError(where + ": key times are not increasing (key " + std::to_string(k) +
                                ": " + std::to_string(s.times[k]) + " after " +
                                std::to_string(s.times[k - 1]) + ")");
        }
        const int comps = mAccessors.components(src.output, where + " output");
        const size_t perKey = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
        const size_t outputCount = mAccessors.count(src.output, where + " output");
        size_t components = size_t(comps);
        if (comps == 1) { // morph weights: one scalar per target per key
            if (outputCount % (s.times.size() * perKey) != 0)
                throw LoadError(where + ": output count " + std::to_string(outputCount) +
                                " is not a multiple of the key count");
            components = outputCount / (s.times.size() * perKey);
        } else if (outputCount != s.times.size() * perKey) {
            throw LoadError(where + ": output has " + std::to_string(outputCount) +
                            " elements, expected " + std::to_string(s.times.size() * perKey));
        }
        s.components = uint32_t(components);
        s.values = mAccessors.readFloats(src.output, comps, where + " output");
        for (float v : s.values)
            if (!std::isfinite(v))
                throw LoadError(where + ": output has a non-finite value");
        return s;
    }

    void importScenes() {
        for (size_t i = 0; i < mModel.scenes.size(); ++i) {
            SceneRoots roots;
            roots.name = mModel.scenes[i].name;
            for (int n : mModel.scenes[i].nodes) {
                if (n < 0 || size_t(n) >= mScene.nodeCount())
                    throw LoadError(indexed("scene", i) + ": node " + std::to_string(n) +
                                    " does not exist");
                roots.roots.push_back(NodeId{uint32_t(n)});
            }
            mScene.sceneRoots.push_back(std::move(roots));
        }
    }

    const tinygltf::Model& mModel;
    const LoadOptions& mOptions;
    std::vector<std::string>& mWarnings;
    AccessorReader mAccessors;
    Scene mScene;
    std::map<uint32_t, ColorSpace> mImageUse;
};

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = text.find('\n', start);
        if (end == std::string::npos)
            end = text.size();
        if (end > start)
            lines.push_back(text.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

} // namespace

namespace {

// The one loading path: bytes of a .gltf or .glb whose external files live in `folder`.
Scene loadFromBytes(const std::vector<uint8_t>& bytes, bool glbName, const fs::path& folder,
                    const LoadOptions& options, std::vector<std::string>& warnings) {
    // The magic decides; a .glb name with other bytes gets the GLB container's error.
    const bool glbMagic = bytes.size() >= 4 && std::equal(bytes.begin(), bytes.begin() + 4,
                                                          reinterpret_cast<const uint8_t*>("glTF"));
    const bool isGlb = glbMagic || glbName;
    GlbChunks chunks;
    if (isGlb)
        chunks = splitGlb(bytes, warnings);
    else
        chunks.json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    if (chunks.json.starts_with("\xEF\xBB\xBF")) {
        // glTF 2.0, 3.2: "JSON MUST use UTF-8 encoding without BOM", and "client
        // implementations MAY ignore the presence of a byte order mark". The validator reports
        // it as an error in a GLB; a .gltf text file commonly gets one from an editor.
        if (isGlb)
            throw LoadError("GLB JSON chunk starts with a UTF-8 byte-order mark (glTF forbids it)");
        warnings.push_back("the JSON starts with a UTF-8 byte-order mark, which glTF forbids; "
                           "it is ignored");
        chunks.json.remove_prefix(3);
    }
    nlohmann::json doc =
        precheckJson(chunks.json, isGlb ? &chunks : nullptr, options.limits, warnings);
    checkReferences(doc);
    if (options.progress) {
        const auto images = doc.find("images");
        options.progress->begin(LoadStage::DecodingImages,
                                images != doc.end() && images->is_array() ? images->size() : 0);
    }
    TinygltfInput input =
        prepareTinygltfInput(std::move(doc), isGlb ? &chunks : nullptr, options.limits);

    CallbackContext ctx;
    std::error_code ec;
    ctx.folder = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    ctx.options = &options;
    ctx.warnings = &warnings;
    ctx.input = &input;

    tinygltf::TinyGLTF gltf;
    gltf.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &ctx});
    gltf.SetImageLoader(&loadImageData, &ctx);
    gltf.SetPreserveImageChannels(false);

    // Always the JSON path: the GLB container was split above and its BIN chunk is served
    // as a resource (TinygltfInput.h).
    tinygltf::Model model;
    std::string err, warn;
    const std::string baseDir = ctx.folder.string();
    const bool ok = gltf.LoadASCIIFromString(&model, &err, &warn, input.json.data(),
                                             unsigned(input.json.size()), baseDir);
    for (auto& line : splitLines(warn))
        warnings.push_back(line);
    if (options.progress && options.progress->cancelRequested())
        throw LoadError(kCancelledMessage);
    if (!ok) {
        std::string message;
        for (const auto& l : splitLines(err))
            message += (message.empty() ? "" : "; ") + l;
        throw LoadError(message.empty() ? "tinygltf could not parse the file" : message);
    }
    restoreAfterParse(input, model);
    decompressMeshes(model, options.limits);
    return Importer(model, options, warnings).run();
}

// Runs `load`, turning every failure into report.error (prefixed with `name`) and prefixing
// warnings with the file name.
template <typename Load>
std::optional<Scene> reported(const std::string& name, const std::string& fileName,
                              LoadReport& report, const LoadOptions& options, Load&& load) {
    std::vector<std::string> warnings;
    std::optional<Scene> scene;
    if (options.progress)
        options.progress->begin(LoadStage::Reading, 0);
    try {
        scene = load(warnings);
    } catch (const LoadError& e) {
        report.error = name + ": " + e.what();
    } catch (const std::bad_alloc&) {
        report.error = name + ": out of memory while loading";
    } catch (const std::exception& e) {
        report.error = name + ": " + e.what();
    }
    for (auto& w : warnings)
        report.warnings.push_back(fileName + ": " + w);
    if (options.progress)
        options.progress->begin(LoadStage::Done, 0);
    return scene;
}

} // namespace

std::optional<Scene> loadGltf(const std::filesystem::path& path, LoadReport& report,
                              const LoadOptions& options) {
    return reported(path.string(), path.filename().string(), report, options, [&](auto& warnings) {
        const std::vector<uint8_t> bytes = readFile(path, options.limits.maxFileBytes);
        std::error_code ec;
        return loadFromBytes(bytes, path.extension() == ".glb",
                             fs::absolute(path, ec).parent_path(), options, warnings);
    });
}

std::optional<Scene> loadGltfFromMemory(std::span<const uint8_t> bytes,
                                        const std::filesystem::path& folder,
                                        const std::string& name, LoadReport& report,
                                        const LoadOptions& options) {
    return reported(name, name, report, options, [&](auto& warnings) {
        if (bytes.size() > options.limits.maxFileBytes)
            throw LoadError(std::to_string(bytes.size()) + " bytes exceed the limit of " +
                            std::to_string(options.limits.maxFileBytes));
        const std::vector<uint8_t> copy(bytes.begin(), bytes.end());
        return loadFromBytes(copy, fs::path(name).extension() == ".glb", folder, options, warnings);
    });
}

} // namespace penumbra
