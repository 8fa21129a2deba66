#include "MaterialImport.h"

#include "ExtensionValues.h"
#include "LoadError.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <utility>

namespace penumbra {
namespace {

class MaterialImporter {
public:
    MaterialImporter(const tinygltf::Model& model, const std::vector<Texture>& textures,
                     std::vector<Image>& images, std::vector<std::string>& warnings)
        : mModel(model), mTextures(textures), mImages(images), mWarnings(warnings) {}

    std::vector<Material> run() {
        std::vector<Material> materials;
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
            importLayers(src.extensions, m, where);
            if (src.alphaMode == "MASK")
                m.alphaMode = AlphaMode::Mask;
            else if (src.alphaMode == "BLEND")
                m.alphaMode = AlphaMode::Blend;
            else if (!src.alphaMode.empty() && src.alphaMode != "OPAQUE")
                mWarnings.push_back(where + ": unknown alphaMode '" + src.alphaMode +
                                    "', using OPAQUE");
            m.alphaCutoff = float(src.alphaCutoff);
            m.doubleSided = src.doubleSided;
            assignTexcoordSlots(m, where);
            markColorSpace(m.baseColorTexture, ColorSpace::Srgb);
            markColorSpace(m.emissiveTexture, ColorSpace::Srgb);
            markColorSpace(m.metallicRoughnessTexture, ColorSpace::Linear);
            markColorSpace(m.normalTexture, ColorSpace::Linear);
            markColorSpace(m.occlusionTexture, ColorSpace::Linear);
            markColorSpace(m.specularTexture, ColorSpace::Linear);
            markColorSpace(m.specularColorTexture, ColorSpace::Srgb);
            for (const TextureRef* ref :
                 {&m.transmissionTexture, &m.clearcoat.texture, &m.clearcoat.roughnessTexture,
                  &m.clearcoat.normalTexture, &m.sheen.roughnessTexture, &m.volume.thicknessTexture,
                  &m.iridescence.texture, &m.iridescence.thicknessTexture, &m.anisotropy.texture,
                  &m.diffuseTransmission.texture})
                markColorSpace(*ref, ColorSpace::Linear);
            markColorSpace(m.sheen.colorTexture, ColorSpace::Srgb);
            markColorSpace(m.diffuseTransmission.colorTexture, ColorSpace::Srgb);
            materials.push_back(std::move(m));
        }
        return materials;
    }

private:
    TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& extensions,
                          float scale, const std::string& where) {
        TextureRef ref;
        if (index < 0)
            return ref;
        if (size_t(index) >= mTextures.size())
            throw LoadError(where + ": texture " + std::to_string(index) + " does not exist (" +
                            std::to_string(mTextures.size()) + " textures)");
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
        ref.texCoord = uint32_t(set); // the set; assignTexcoordSlots makes it a slot
        return ref;
    }

    // The renderer draws two texture coordinate slots. Sets 0 and 1 stay in their own slot; a
    // higher set takes a slot none of the material's textures uses, so any two sets work. A
    // third distinct set falls back to slot 0, with a warning naming the texture.
    void assignTexcoordSlots(Material& m, const std::string& where) {
        const std::pair<TextureRef*, const char*> refs[] = {
            {&m.baseColorTexture, "baseColorTexture"},
            {&m.metallicRoughnessTexture, "metallicRoughnessTexture"},
            {&m.normalTexture, "normalTexture"},
            {&m.occlusionTexture, "occlusionTexture"},
            {&m.emissiveTexture, "emissiveTexture"},
            {&m.specularTexture, "specularTexture"},
            {&m.specularColorTexture, "specularColorTexture"},
            {&m.transmissionTexture, "transmissionTexture"},
            {&m.clearcoat.texture, "clearcoatTexture"},
            {&m.clearcoat.roughnessTexture, "clearcoatRoughnessTexture"},
            {&m.clearcoat.normalTexture, "clearcoatNormalTexture"},
            {&m.sheen.colorTexture, "sheenColorTexture"},
            {&m.sheen.roughnessTexture, "sheenRoughnessTexture"},
            {&m.volume.thicknessTexture, "thicknessTexture"},
            {&m.iridescence.texture, "iridescenceTexture"},
            {&m.iridescence.thicknessTexture, "iridescenceThicknessTexture"},
            {&m.anisotropy.texture, "anisotropyTexture"},
            {&m.diffuseTransmission.texture, "diffuseTransmissionTexture"},
            {&m.diffuseTransmission.colorTexture, "diffuseTransmissionColorTexture"}};
        std::array<bool, 2> taken{false, false};
        for (const auto& [ref, name] : refs)
            if (ref->valid() && ref->texCoord <= 1)
                taken[ref->texCoord] = true;
        for (const auto& [ref, name] : refs) {
            if (!ref->valid() || ref->texCoord <= 1)
                continue;
            const uint32_t set = ref->texCoord;
            std::optional<uint32_t> slot;
            for (uint32_t s = 0; s < 2 && !slot; ++s)
                if (taken[s] && m.texcoordSets[s] == set)
                    slot = s; // a set placed for an earlier texture
            for (uint32_t s = 2; s-- > 0 && !slot;)
                if (!taken[s])
                    slot = s; // slot 1 first: slot 0 is TEXCOORD_0's more often
            if (!slot) {
                mWarnings.push_back(where + " " + name + ": TEXCOORD_" + std::to_string(set) +
                                    " is a third texture coordinate set in the material (two are "
                                    "drawn); using TEXCOORD_" +
                                    std::to_string(m.texcoordSets[0]));
                ref->texCoord = 0;
                continue;
            }
            taken[*slot] = true;
            m.texcoordSets[*slot] = set;
            ref->texCoord = *slot;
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
            const Field f{*t, "KHR_materials_transmission", where};
            m.transmission = ranged(f, "transmissionFactor", 0.0, 0.0, 1.0);
            m.transmissionTexture = extensionTextureRef(*t, "transmissionTexture", where);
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

    // Where an extension's member is read: its JSON, its name and the material's.
    struct Field {
        const tinygltf::Value& json;
        const char* extension;
        const std::string& where;
    };

    // The number `member` of an extension, `fallback` when absent. Outside [lo, hi] it warns
    // and is clamped; a member that is not a finite number warns and falls back.
    float ranged(const Field& f, const char* member, double fallback, double lo, double hi) {
        if (!f.json.IsObject() || !f.json.Has(member))
            return float(fallback);
        const tinygltf::Value& v = f.json.Get(member);
        const std::string at = f.where + ": " + f.extension + " " + member;
        if (!(v.IsNumber() || v.IsInt()) || !std::isfinite(v.GetNumberAsDouble())) {
            mWarnings.push_back(at + " is not a finite number; using " + number(fallback));
            return float(fallback);
        }
        const double value = v.GetNumberAsDouble();
        if (value < lo || value > hi) {
            const double used = std::clamp(value, lo, hi);
            mWarnings.push_back(at + " " + number(value) + " is outside [" + number(lo) + ", " +
                                number(hi) + "]; using " + number(used));
            return float(used);
        }
        return float(value);
    }

    // An RGB member, each component as ranged() reads a number.
    glm::vec3 rangedColor(const Field& f, const char* member, glm::vec3 fallback) {
        if (!f.json.IsObject() || !f.json.Has(member))
            return fallback;
        const tinygltf::Value& c = f.json.Get(member);
        const std::string at = f.where + ": " + f.extension + " " + member;
        if (!c.IsArray() || c.ArrayLen() != 3) {
            mWarnings.push_back(at + " is not an array of 3 numbers; using the default");
            return fallback;
        }
        glm::vec3 color;
        for (int i = 0; i < 3; ++i) {
            const tinygltf::Value& v = c.Get(i);
            const double value = v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : NAN;
            if (!std::isfinite(value)) {
                mWarnings.push_back(at + "[" + std::to_string(i) +
                                    "] is not a finite number; using the default");
                return fallback;
            }
            if (value < 0.0 || value > 1.0)
                mWarnings.push_back(at + "[" + std::to_string(i) + "] " + number(value) +
                                    " is outside [0, 1]; using " +
                                    number(std::clamp(value, 0.0, 1.0)));
            color[i] = float(std::clamp(value, 0.0, 1.0));
        }
        return color;
    }

    static std::string number(double value) {
        char text[32];
        std::snprintf(text, sizeof text, "%g", value);
        return text;
    }

    // The layered extensions: clearcoat, sheen, volume, iridescence, anisotropy, dispersion,
    // diffuse transmission. Values outside the ranges the extensions define warn and are
    // clamped; the extensions the classic model cannot draw warn that they are not drawn
    // (docs/materials.md says what each becomes).
    void importLayers(const tinygltf::ExtensionMap& extensions, Material& m,
                      const std::string& where) {
        constexpr double kHuge = 3.4e38;
        if (const auto* e = extensionValue(extensions, "KHR_materials_clearcoat")) {
            const Field f{*e, "KHR_materials_clearcoat", where};
            m.clearcoat.factor = ranged(f, "clearcoatFactor", 0.0, 0.0, 1.0);
            m.clearcoat.texture = extensionTextureRef(*e, "clearcoatTexture", where);
            m.clearcoat.roughness = ranged(f, "clearcoatRoughnessFactor", 0.0, 0.0, 1.0);
            m.clearcoat.roughnessTexture =
                extensionTextureRef(*e, "clearcoatRoughnessTexture", where);
            m.clearcoat.normalTexture = extensionTextureRef(*e, "clearcoatNormalTexture", where);
        }
        if (const auto* e = extensionValue(extensions, "KHR_materials_sheen")) {
            const Field f{*e, "KHR_materials_sheen", where};
            m.sheen.color = rangedColor(f, "sheenColorFactor", glm::vec3(0.0f));
            m.sheen.colorTexture = extensionTextureRef(*e, "sheenColorTexture", where);
            m.sheen.roughness = ranged(f, "sheenRoughnessFactor", 0.0, 0.0, 1.0);
            m.sheen.roughnessTexture = extensionTextureRef(*e, "sheenRoughnessTexture", where);
        }
        if (const auto* e = extensionValue(extensions, "KHR_materials_volume")) {
            const Field f{*e, "KHR_materials_volume", where};
            m.volume.thicknessFactor = ranged(f, "thicknessFactor", 0.0, 0.0, kHuge);
            m.volume.thicknessTexture = extensionTextureRef(*e, "thicknessTexture", where);
            m.volume.attenuationColor = rangedColor(f, "attenuationColor", glm::vec3(1.0f));
            // The extension: a positive distance; absent means infinity (kept as 0 here).
            m.volume.attenuationDistance = e->Has("attenuationDistance")
                                               ? ranged(f, "attenuationDistance", 0.0, 1e-30, kHuge)
                                               : 0.0f;
        }
        if (const auto* e = extensionValue(extensions, "KHR_materials_iridescence")) {
            const Field f{*e, "KHR_materials_iridescence", where};
            Iridescence& i = m.iridescence;
            i.factor = ranged(f, "iridescenceFactor", 0.0, 0.0, 1.0);
            i.texture = extensionTextureRef(*e, "iridescenceTexture", where);
            i.ior = ranged(f, "iridescenceIor", 1.3, 1.0, kHuge);
            i.thicknessMinimum = ranged(f, "iridescenceThicknessMinimum", 100.0, 0.0, kHuge);
            i.thicknessMaximum = ranged(f, "iridescenceThicknessMaximum", 400.0, 0.0, kHuge);
            i.thicknessTexture = extensionTextureRef(*e, "iridescenceThicknessTexture", where);
            if (i.factor > 0.0f)
                mWarnings.push_back(where +
                                    ": KHR_materials_iridescence is not drawn (the classic "
                                    "model has no thin-film interference); the base material "
                                    "is shown");
        }
        if (const auto* e = extensionValue(extensions, "KHR_materials_anisotropy")) {
            const Field f{*e, "KHR_materials_anisotropy", where};
            m.anisotropy.strength = ranged(f, "anisotropyStrength", 0.0, 0.0, 1.0);
            m.anisotropy.rotation = ranged(f, "anisotropyRotation", 0.0, -kHuge, kHuge);
            m.anisotropy.texture = extensionTextureRef(*e, "anisotropyTexture", where);
            if (m.anisotropy.strength > 0.0f)
                mWarnings.push_back(where +
                                    ": KHR_materials_anisotropy is not drawn (the highlight "
                                    "stays round, with the base roughness)");
        }
        if (const auto* e = extensionValue(extensions, "KHR_materials_dispersion")) {
            const Field f{*e, "KHR_materials_dispersion", where};
            m.dispersion = ranged(f, "dispersion", 0.0, 0.0, kHuge);
            if (m.dispersion > 0.0f)
                mWarnings.push_back(where +
                                    ": KHR_materials_dispersion is not drawn (transmission is "
                                    "blended, not refracted, so there is nothing to disperse)");
        }
        if (const auto* e = extensionValue(extensions, "KHR_materials_diffuse_transmission")) {
            const Field f{*e, "KHR_materials_diffuse_transmission", where};
            DiffuseTransmission& d = m.diffuseTransmission;
            d.factor = ranged(f, "diffuseTransmissionFactor", 0.0, 0.0, 1.0);
            d.texture = extensionTextureRef(*e, "diffuseTransmissionTexture", where);
            d.color = rangedColor(f, "diffuseTransmissionColorFactor", glm::vec3(1.0f));
            d.colorTexture = extensionTextureRef(*e, "diffuseTransmissionColorTexture", where);
            if (d.colorTexture.valid())
                mWarnings.push_back(where +
                                    ": KHR_materials_diffuse_transmission "
                                    "diffuseTransmissionColorTexture is not sampled (the colour "
                                    "factor alone)");
        }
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
        // normalTextureInfo's scale (clearcoatNormalTexture); 1 for the other slots.
        return textureRef(int(index), int(numberOr(info, "texCoord", 0.0)), extensions,
                          float(numberOr(info, "scale", 1.0)), at);
    }

    // Base colour and emissive images are sRGB, data images linear (glTF 2.0, 3.9.2); an
    // image used both ways is marked Mixed so the renderer can make two views of it.
    void markColorSpace(const TextureRef& ref, ColorSpace space) {
        if (!ref.valid())
            return;
        const ImageId id = mTextures[ref.texture.index()].image;
        if (!id.valid())
            return;
        auto& seen = mImageUse.try_emplace(id.value, space).first->second;
        if (seen != space)
            seen = ColorSpace::Mixed;
        mImages[id.index()].colorSpace = seen;
    }

    const tinygltf::Model& mModel;
    const std::vector<Texture>& mTextures;
    std::vector<Image>& mImages;
    std::vector<std::string>& mWarnings;
    std::map<uint32_t, ColorSpace> mImageUse; // how the materials so far use each image
};

} // namespace

std::vector<Material> importMaterials(const tinygltf::Model& model,
                                      const std::vector<Texture>& textures,
                                      std::vector<Image>& images,
                                      std::vector<std::string>& warnings) {
    return MaterialImporter(model, textures, images, warnings).run();
}

std::vector<std::string> importMaterialVariantNames(const tinygltf::Model& model,
                                                    std::vector<std::string>& warnings) {
    std::vector<std::string> names;
    const auto* e = extensionValue(model.extensions, "KHR_materials_variants");
    if (!e || !e->Has("variants") || !e->Get("variants").IsArray())
        return names;
    const tinygltf::Value& variants = e->Get("variants");
    for (size_t i = 0; i < variants.ArrayLen(); ++i) {
        const tinygltf::Value& v = variants.Get(int(i));
        if (v.IsObject() && v.Has("name") && v.Get("name").IsString()) {
            names.push_back(v.Get("name").Get<std::string>());
        } else {
            names.push_back(std::to_string(i));
            warnings.push_back("KHR_materials_variants variant " + std::to_string(i) +
                               " has no name; calling it '" + names.back() + "'");
        }
    }
    return names;
}

} // namespace penumbra
