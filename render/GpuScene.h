#pragma once
// The GPU copy of a Scene's meshes and textures: the one bridge from scene data to GL objects
// (like Magnum's MeshTools::compile). Built once per scene; node transforms, lights and
// materials are read from the Scene every frame, so animation needs no re-upload.

#include "render/gl/GlHandle.h"

#include "scenegraph/PhongMapping.h"
#include "scenegraph/Scene.h"

#include <map>
#include <vector>

namespace penumbra {

struct GpuPrimitive {
    GlVertexArray vertexArray;
    std::vector<GlBuffer> buffers; // one per attribute, plus the index buffer
    PrimitiveMode mode = PrimitiveMode::Triangles;
    GLenum drawMode = GL_TRIANGLES; // GL_POINTS, GL_LINES or GL_TRIANGLES, from `mode`
    GLsizei elementCount = 0;
    bool indexed = false;
    bool hasTangents = false;
    bool hasColors = false;
    MaterialId material;
    Aabb bounds;                       // model space
    const Primitive* source = nullptr; // the scene's primitive (deformation bounds)
    // Deformation data, uploaded only for primitives that have it (shader storage buffers read
    // by gl_VertexID): skin influences, and morph displacements with their layout
    // (shaders/common/morph.glsl).
    GlBuffer influences;
    uint32_t influenceSets = 0;
    GlBuffer morphDisplacements;
    uint32_t morphTargets = 0, morphSlots = 0, vertexCount = 0;
    int morphNormalSlot = -1, morphTangentSlot = -1;

    // Points and lines are drawn unlit and neither cast nor receive shadows (docs/rendering.md,
    // "Points and lines"): they have no area to block light with.
    bool castsShadow() const { return mode == PrimitiveMode::Triangles; }
};

struct GpuMesh {
    std::vector<GpuPrimitive> primitives; // every primitive with vertices, in the mesh's order
};

class GpuScene {
public:
    explicit GpuScene(const Scene& scene);

    const Scene& scene() const { return *mScene; }
    const GpuMesh& mesh(MeshId id) const { return mMeshes[id.index()]; }
    // The material of a primitive; the glTF default material for an invalid id.
    const Material& material(MaterialId id) const;
    const PhongMaterial& phongMaterial(MaterialId id) const;
    // The GL texture of a scene texture, decoded as sRGB (base colour, emissive) or linear;
    // 0 when the image was not decoded or the texture is not one of the upload's (added to
    // the Scene since). Created on first use.
    GLuint texture(TextureId id, bool srgb);
    // The upload's sampler of a texture; 0 for a texture the upload does not have.
    GLuint sampler(TextureId id) const {
        return id.valid() && id.index() < mSamplers.size() ? mSamplers[id.index()].id() : 0;
    }
    // The most anisotropic samples per lookup of the mipmapped, linearly magnified textures
    // (RenderSettings::textureAnisotropy; 1: plain trilinear). Sets the samplers only when
    // it changes, from the filters they were made with: it reads nothing of the Scene, whose
    // texture list may have changed since the upload.
    void setMaxAnisotropy(int samples);
    // Each primitive's material again from its Scene primitive: a KHR_materials_variants switch
    // (scenegraph/MaterialVariants.h) is scene state, read as the frame starts.
    void syncMaterials();
    // The instance matrices of an EXT_mesh_gpu_instancing node (0 when it has none): those that
    // keep the winding first, then those that mirror it (negative determinant), each in the
    // node's order.
    GLuint instanceBuffer(NodeId id) const {
        return id.index() < mInstanceBuffers.size() ? mInstanceBuffers[id.index()].id() : 0;
    }
    // How many of the node's instances mirror (the last ones of instanceBuffer).
    uint32_t mirroredInstances(NodeId id) const {
        return id.index() < mMirroredInstances.size() ? mMirroredInstances[id.index()] : 0;
    }
    // Primitives not uploaded because they have no vertices (a scene built in code; the loader
    // keeps none).
    size_t skippedPrimitives() const { return mSkippedPrimitives; }

private:
    const Scene* mScene;
    std::vector<GpuMesh> mMeshes;
    std::vector<PhongMaterial> mPhongMaterials;
    Material mDefaultMaterial;
    PhongMaterial mDefaultPhongMaterial;
    std::vector<GlSampler> mSamplers;
    // Per sampler: mipmapped with a linear magnification filter, the only ones that get
    // anisotropic filtering (with it, llvmpipe blends texels even for NEAREST samplers, which
    // pixel art must not get).
    std::vector<bool> mAnisotropic;
    int mMaxAnisotropy = 0;                   // 0: not set yet
    std::vector<GlBuffer> mInstanceBuffers;   // per node; empty handles for the others
    std::vector<uint32_t> mMirroredInstances; // per node
    std::map<std::pair<uint32_t, bool>, GlTexture> mTextures;
    size_t mSkippedPrimitives = 0;
};

} // namespace penumbra
