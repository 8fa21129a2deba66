#pragma once
// CPU-side geometry: attribute arrays as glTF defines them, already decoded to float and with
// line strips and loops expanded to segment lists and triangle strips and fans to triangle lists
// (scenegraph/PrimitiveTopology.h), so every consumer sees one layout per kind.

#include "Bounds.h"
#include "Ids.h"
#include "Skin.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace penumbra {

// What a primitive draws: points (glTF POINTS), line segments (LINES, LINE_STRIP, LINE_LOOP) or
// triangles (TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN); every element list is whole (a multiple
// of 2 for lines, of 3 for triangles). The numbers are glTF's for those lists (and what the
// benchmark's pinned scene digests hash).
enum class PrimitiveMode { Points = 0, Lines = 1, Triangles = 4 };

struct MorphTarget {
    std::vector<glm::vec3> positions; // displacements, empty when the target has none
    std::vector<glm::vec3> normals;
    std::vector<glm::vec3> tangents;
};

// KHR_materials_variants: the material a primitive takes in one of the file's variants
// (Scene::materialVariants).
struct VariantMaterial {
    uint32_t variant = 0;
    MaterialId material;
};

struct Primitive {
    PrimitiveMode mode = PrimitiveMode::Triangles;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec4> tangents; // xyz tangent, w = bitangent sign
    std::array<std::vector<glm::vec2>, 2> texcoords;
    std::vector<glm::vec4> colors; // COLOR_0, RGB files get alpha 1
    std::vector<uint32_t> indices; // empty: draw vertices in order
    std::vector<MorphTarget> targets;
    // Skinning: influenceSets JOINTS_n/WEIGHTS_n pairs per vertex, vertex-major (vertex v's set
    // s at v * influenceSets + s); empty for a rigid primitive.
    std::vector<SkinInfluence> influences;
    uint32_t influenceSets = 0;
    // Per joint index: the bounds of the vertices it moves with a nonzero weight (model space);
    // per morph target: the bounds of its POSITION displacements. computeDeformationBounds()
    // (PosedBounds.h) fills both.
    std::vector<Aabb> jointBounds;
    std::vector<Aabb> targetBounds;
    MaterialId material; // invalid: the glTF default material
    // KHR_materials_variants: the file's own `material` (what selecting no variant restores) and
    // the materials its mappings name; selectMaterialVariant() (MaterialVariants.h) switches.
    MaterialId fileMaterial;
    std::vector<VariantMaterial> variantMaterials;
    Aabb bounds;                    // from the POSITION accessor
    bool normalsGenerated = false;  // flat normals made on load because the file had none
    bool tangentsGenerated = false; // MikkTSpace tangents made on load (normal map, no TANGENT)

    bool skinned() const { return influenceSets > 0; }
    bool morphed() const { return !targets.empty(); }
    size_t vertexCount() const { return positions.size(); }
    size_t elementCount() const { return indices.empty() ? positions.size() : indices.size(); }
    size_t triangleCount() const {
        return mode == PrimitiveMode::Triangles ? elementCount() / 3 : 0;
    }
};

struct Mesh {
    std::string name;
    std::vector<Primitive> primitives;
    std::vector<float> weights; // default morph weights
    Aabb bounds;

    size_t triangleCount() const {
        size_t n = 0;
        for (const auto& p : primitives)
            n += p.triangleCount();
        return n;
    }
};

} // namespace penumbra
