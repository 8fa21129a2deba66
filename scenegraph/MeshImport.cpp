#include "MeshImport.h"

#include "ExtensionValues.h"
#include "GltfConstants.h"
#include "LoadError.h"
#include "MaterialImport.h"
#include "PosedBounds.h"
#include "PrimitiveTopology.h"
#include "ProgressStep.h"
#include "SkinImport.h"
#include "TangentGenerator.h"

#include <array>
#include <cmath>
#include <optional>

namespace penumbra {
namespace {

class MeshImporter {
public:
    MeshImporter(const tinygltf::Model& model, const AccessorReader& accessors,
                 const std::vector<Material>& materials, std::vector<std::string>& warnings,
                 LoadProgress* progress)
        : mModel(model), mAccessors(accessors), mMaterials(materials), mWarnings(warnings),
          mProgress(progress) {}

    std::vector<Mesh> run() {
        std::vector<Mesh> meshes;
        for (size_t m = 0; m < mModel.meshes.size(); ++m) {
            stepProgress(mProgress);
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
            meshes.push_back(std::move(mesh));
        }
        return meshes;
    }

private:
    // The list a mode draws as: strips, fans and loops are expanded to it (listElements).
    static PrimitiveMode listMode(gltf::Mode mode) {
        switch (mode) {
        case gltf::Mode::Points:
            return PrimitiveMode::Points;
        case gltf::Mode::Lines:
        case gltf::Mode::LineLoop:
        case gltf::Mode::LineStrip:
            return PrimitiveMode::Lines;
        default: // Triangles, strips and fans
            return PrimitiveMode::Triangles;
        }
    }

    static const char* modeName(gltf::Mode mode) {
        switch (mode) {
        case gltf::Mode::Points:
            return "POINTS";
        case gltf::Mode::Lines:
            return "LINES";
        case gltf::Mode::LineLoop:
            return "LINE_LOOP";
        case gltf::Mode::LineStrip:
            return "LINE_STRIP";
        case gltf::Mode::TriangleStrip:
            return "TRIANGLE_STRIP";
        case gltf::Mode::TriangleFan:
            return "TRIANGLE_FAN";
        default:
            return "TRIANGLES";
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
        mAccessors.checkDeclaredBounds(pos->second, where + " POSITION");
        const size_t n = p.positions.size();
        p.normals = readAttribute<glm::vec3>(src.attributes, "NORMAL", n, where);
        p.tangents = readAttribute<glm::vec4>(src.attributes, "TANGENT", n, where);
        // The two texture coordinate slots hold the sets the material's textures use
        // (Material::texcoordSets: TEXCOORD_0 and TEXCOORD_1 unless a texture uses a higher set).
        std::array<uint32_t, 2> sets{0, 1};
        if (src.material >= 0 && size_t(src.material) < mMaterials.size())
            sets = mMaterials[size_t(src.material)].texcoordSets;
        for (size_t slot = 0; slot < 2; ++slot)
            p.texcoords[slot] = readAttribute<glm::vec2>(
                src.attributes, ("TEXCOORD_" + std::to_string(sets[slot])).c_str(), n, where);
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
            if (size_t(src.material) >= mMaterials.size())
                throw LoadError(where + ": material " + std::to_string(src.material) +
                                " does not exist (" + std::to_string(mMaterials.size()) +
                                " materials)");
            p.material = MaterialId{uint32_t(src.material)};
        }
        p.fileMaterial = p.material;
        importVariantMappings(src, p, where);
        if (!listElements(p, gltf::Mode(src.mode), where))
            return std::nullopt;

        for (size_t t = 0; t < src.targets.size(); ++t) {
            const std::string w = where + " target " + std::to_string(t);
            MorphTarget target;
            target.positions = readAttribute<glm::vec3>(src.targets[t], "POSITION", n, w);
            target.normals = readAttribute<glm::vec3>(src.targets[t], "NORMAL", n, w);
            target.tangents = readAttribute<glm::vec3>(src.targets[t], "TANGENT", n, w);
            p.targets.push_back(std::move(target));
        }

        // Normalized integer positions declare their bounds as stored integers: the box is
        // those converted as the positions are.
        const AccessorReader::Bounds declared =
            mAccessors.declaredBounds(pos->second, where + " POSITION");
        if (declared.min.size() == 3) {
            p.bounds.min = {declared.min[0], declared.min[1], declared.min[2]};
            p.bounds.max = {declared.max[0], declared.max[1], declared.max[2]};
        } else {
            for (const auto& v : p.positions)
                p.bounds.extend(glm::dvec3(v));
        }
        if (p.normals.empty() && p.mode == PrimitiveMode::Triangles)
            generateFlatNormals(p);
        if (p.tangents.empty() && p.material.valid()) {
            // The base's normal map, else the clearcoat's: either needs tangents.
            const Material& material = mMaterials[p.material.index()];
            const TextureRef& normalMap = material.normalTexture.valid()
                                              ? material.normalTexture
                                              : material.clearcoat.normalTexture;
            if (normalMap.valid()) {
                generateTangents(p, normalMap.texCoord);
                p.tangentsGenerated = !p.tangents.empty();
            }
        }
        computeDeformationBounds(p);
        return p;
    }

    // KHR_materials_variants' mappings of a primitive: which material each variant gives it.
    void importVariantMappings(const tinygltf::Primitive& src, Primitive& p,
                               const std::string& where) {
        const auto* e = extensionValue(src.extensions, "KHR_materials_variants");
        if (!e || !e->Has("mappings") || !e->Get("mappings").IsArray())
            return;
        const size_t variantCount = variantNames().size();
        const tinygltf::Value& mappings = e->Get("mappings");
        for (size_t m = 0; m < mappings.ArrayLen(); ++m) {
            const std::string at = where + " KHR_materials_variants mapping " + std::to_string(m);
            const tinygltf::Value& mapping = mappings.Get(int(m));
            const double material = numberOr(mapping, "material", -1.0);
            if (!(material >= 0.0 && material == std::floor(material) &&
                  material < double(mMaterials.size())))
                throw LoadError(at + ": material " + std::to_string(material) +
                                " does not exist (" + std::to_string(mMaterials.size()) +
                                " materials)");
            if (!mapping.Has("variants") || !mapping.Get("variants").IsArray())
                throw LoadError(at + ": has no variants array");
            const tinygltf::Value& variants = mapping.Get("variants");
            for (size_t v = 0; v < variants.ArrayLen(); ++v) {
                const tinygltf::Value& index = variants.Get(int(v));
                const double variant =
                    index.IsNumber() || index.IsInt() ? index.GetNumberAsDouble() : -1.0;
                if (!(variant >= 0.0 && variant == std::floor(variant) &&
                      variant < double(variantCount)))
                    throw LoadError(at + ": variant " + std::to_string(variant) +
                                    " does not exist (" + std::to_string(variantCount) +
                                    " variants)");
                p.variantMaterials.push_back({uint32_t(variant), MaterialId{uint32_t(material)}});
            }
        }
    }

    const std::vector<std::string>& variantNames() {
        if (!mVariantNames) {
            std::vector<std::string> ignored; // importModel() reports the names' warnings
            mVariantNames = importMaterialVariantNames(mModel, ignored);
        }
        return *mVariantNames;
    }

    // Strips, fans and loops become lists (PrimitiveTopology.h) so the renderer and the counts
    // see one layout per kind. An incomplete last segment or triangle of a list is dropped with a
    // warning, as GL (and so three.js) draws it: not at all. False, with a warning: nothing is
    // left to draw (a strip of two vertices), and the primitive is skipped.
    bool listElements(Primitive& p, gltf::Mode mode, const std::string& where) {
        p.mode = listMode(mode);
        const size_t count = p.elementCount();
        const std::string what = where + ": " + modeName(mode) + " with " + std::to_string(count) +
                                 (count == 1 ? " element" : " elements");
        // Elements per point, segment or triangle; also the fewest a strip, loop or fan needs.
        const size_t perElement = p.mode == PrimitiveMode::Lines       ? 2
                                  : p.mode == PrimitiveMode::Triangles ? 3
                                                                       : 1;
        if (count < perElement) {
            mWarnings.push_back(what +
                                (p.mode == PrimitiveMode::Points  ? " has no point"
                                 : p.mode == PrimitiveMode::Lines ? " has no line"
                                                                  : " has no triangle") +
                                "; the primitive is skipped");
            return false;
        }
        switch (mode) {
        case gltf::Mode::LineStrip:
            p.indices = lineStripToList(elementOrder(p));
            return true;
        case gltf::Mode::LineLoop:
            p.indices = lineLoopToList(elementOrder(p));
            return true;
        case gltf::Mode::TriangleStrip:
            p.indices = triangleStripToList(elementOrder(p));
            return true;
        case gltf::Mode::TriangleFan:
            p.indices = triangleFanToList(elementOrder(p));
            return true;
        default:
            break;
        }
        if (const size_t leftover = count % perElement; leftover != 0) {
            mWarnings.push_back(what + ", not a multiple of " + std::to_string(perElement) +
                                (leftover == 1 ? "; the last element is dropped"
                                               : "; the last 2 elements are dropped"));
            p.indices = elementOrder(p);
            p.indices.resize(count - leftover);
        }
        return true;
    }

    // The order a primitive's elements are drawn in: its indices, or 0..n-1 without them.
    static std::vector<uint32_t> elementOrder(const Primitive& p) {
        if (!p.indices.empty())
            return p.indices;
        std::vector<uint32_t> order(p.positions.size());
        for (size_t i = 0; i < order.size(); ++i)
            order[i] = uint32_t(i);
        return order;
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

    const tinygltf::Model& mModel;
    const AccessorReader& mAccessors;
    const std::vector<Material>& mMaterials;
    std::vector<std::string>& mWarnings;
    std::optional<std::vector<std::string>> mVariantNames; // read on first use
    LoadProgress* mProgress;
};

} // namespace

std::vector<Mesh> importMeshes(const tinygltf::Model& model, const AccessorReader& accessors,
                               const std::vector<Material>& materials,
                               std::vector<std::string>& warnings, LoadProgress* progress) {
    return MeshImporter(model, accessors, materials, warnings, progress).run();
}

} // namespace penumbra
