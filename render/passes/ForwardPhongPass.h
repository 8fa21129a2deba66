#pragma once
// Pass 2: per-fragment Phong (digest eq. 2.0-2.4) with emission over every light of the scene
// (a shader storage buffer sized to the scene, no fixed cap), shadowed with PCF. Opaque and mask
// primitives first, front to back by their bounds' centre (the depth test then rejects hidden
// fragments before they are shaded), ties by shader variant and material to cut state changes,
// then blended ones back to front without writing depth or velocity. Each draw uses the phong
// variant of its features (PhongVariant), built on first use and cached with its uniform
// locations.
//
// Reads: the draw list, the GPU scene's meshes, materials and textures, the light table, the
// shadow pass's maps, the joint matrices and morph weights, the clustered light lists.
// Writes: targets.hdrColor, velocity and depth (and shadowFactors with
// settings.shadowFactorOutput); with Inputs::toDisplay targets.display and depth instead.

#include "render/DeformationBuffers.h"
#include "render/DrawList.h"
#include "render/GpuLight.h"
#include "render/RenderTargets.h"
#include "render/core/LightClusters.h"
#include "render/core/RenderSettings.h"
#include "render/core/ShutterMotion.h"
#include "render/gl/GlHandle.h"
#include "render/gl/ShaderLibrary.h"

#include "render/passes/MaterialLayerUniforms.h"
#include "render/passes/PhongVariant.h"
#include "render/passes/ShadowPass.h"
#include "shaders/common/bindings.glsl"

#include <map>
#include <vector>

namespace penumbra {

class ForwardPhongPass {
public:
    struct Inputs {
        GpuScene& gpuScene;
        const DrawList& draws;
        const FrameContext& frame;
        const RenderSettings& settings;
        // In shader order (LightTable::gpuLights(); render/core/LightTable.h has the rule).
        const std::vector<GpuLight>& lights;
        const ShadowPass::Outputs& shadows;
        RenderTargets& targets;
        // Velocity source `shutter`: velocities between these open and close matrices instead
        // of previous and current. Null: previous/current.
        const ShutterMotion* shutterMotion = nullptr;
        // The frame's joint matrices and morph weights; null when no item is deformed.
        const DeformationBuffers* deformation = nullptr;
        // Straight to targets.directFramebuffer: the display value (exposure, tone mapping,
        // sRGB) and depth, no HDR colour, no velocity. Needs no blended draws (they blend in
        // linear colour) and no shadow-factor output.
        bool toDisplay = false;
        // The frame's clustered light lists, built for `lights`; null: every fragment loops over
        // every light.
        const LightClusters* clusters = nullptr;
    };
    // What execute() wrote (0: a target it did not write) and the work it did.
    struct Outputs {
        GLuint framebuffer = 0;   // targets.mainFramebuffer, or directFramebuffer (toDisplay)
        GLuint color = 0;         // targets.hdrColor, or targets.display (toDisplay)
        GLuint velocity = 0;      // targets.velocity
        GLuint depth = 0;         // targets.depth
        GLuint shadowFactors = 0; // targets.shadowFactors (settings.shadowFactorOutput)
        size_t draws = 0;
        size_t instances = 0; // primitives drawn, each instance of an instanced draw counted
        size_t programSwitches = 0;
    };

    explicit ForwardPhongPass(ShaderLibrary& shaders) : mShaders(shaders) {}
    Outputs execute(const Inputs& inputs);

    // The frame's part of the variant: light types present, shadow map counts, PCF mode,
    // shutter velocities, the shadow-factor output, the display output's tone mapping and
    // clustered light lists.
    static PhongVariant frameVariant(const Inputs& inputs);
    // The variant of one primitive in a frame (material and primitive flags added).
    static PhongVariant variantFor(GpuScene& gpuScene, const GpuPrimitive& primitive,
                                   const PhongVariant& frame);
    // The same for a draw: adds the deformation flags of a skinned, morphed or instanced item.
    static PhongVariant variantFor(GpuScene& gpuScene, const DrawItem& item,
                                   const PhongVariant& frame);
    // The Skinning, MorphTargets and Instancing flags an item needs (0 for a rigid one).
    static uint32_t deformationFlags(const DrawItem& item);
    // The program of a variant (built on first use); for tests that inspect variants.
    const Program& program(const PhongVariant& variant) { return *variantProgram(variant).program; }

private:
    struct VariantProgram {
        const Program* program = nullptr;
        GLint model, normalMatrix, previousModelViewProjection, closeModelViewProjection;
        GLint viewProjection;
        GLint ambient, diffuse, specular, emission, shininess, alphaCutoff;
        GLint baseTexcoord, baseTransform, emissiveTexcoord, emissiveTransform;
        GLint normalTexcoord, normalTransform, normalScale;
        GLint metallicRoughnessTexcoord, metallicRoughnessTransform, metallicFactor;
        GLint roughnessFactor, dielectricSpecular, diffuseWeight, baseColorFactor;
        GLint occlusionTexcoord, occlusionTransform, occlusionStrength;
        GLint specularTexcoord, specularTransform, specularColorTexcoord, specularColorTransform;
        GLint iorF0, specularFactor, specularColorFactor;
        GLint sceneAmbient, lightCount, linearSpotRamp, poissonRadius, shadowDepth, exposure;
        GLint cascadeSplits, cascadeAtlas, cascadeNormalOffsets, cascadeDepth, cascadeViewForward;
        GLint cascadeLightRotation;
        GLint clusterGrid, clusterTile, clusterDepth, viewForward, globalLightCount;
        DeformationBuffers::Uniforms deformation;
        MaterialLayerUniforms layers;
    };
    struct PreparedDraw {
        const DrawItem* item;
        const VariantProgram* program;
        uint64_t variantKey;
        uint32_t material;
        uint32_t order; // position in the draw list: ties keep it
    };
    // What every draw of a frame shares, worked out once per execute().
    struct FrameState {
        PhongVariant features; // frameVariant()
        size_t lightCount = 0;
        size_t maps2D = 0; // lights [0, maps2D) use 2D map i
        glm::mat4 viewProjection{1.0f};
        glm::dmat4 toRelative{1.0}, previousViewProjection{1.0};
    };
    // What the last draw left bound: a draw with the same program (material) sets none of its
    // frame (material) uniforms again.
    struct BoundState {
        const VariantProgram* program = nullptr;
        uint32_t material = 0;
    };
    const VariantProgram& variantProgram(const PhongVariant& variant);

    // The steps of execute(), in order.
    void uploadLights(const Inputs& in);
    static void growBuffer(GlBuffer& buffer, size_t& capacity, size_t elements, size_t elementBytes,
                           const char* label);
    static void bindShadowMaps(const ShadowPass::Outputs& shadows);
    FrameState frameState(const Inputs& in); // also fills mShadowDepth
    // Binds and clears the framebuffer; returns what it will hold.
    static Outputs clearTargets(const Inputs& in);
    // Fills mPrepared with the visible draws; returns where the blended ones start.
    size_t prepareDraws(const Inputs& in, const PhongVariant& features);
    void drawRange(const Inputs& in, const FrameState& frame, size_t begin, size_t end,
                   BoundState& bound, Outputs& out);
    // The uniforms of a draw, by how often they change: per program, per material, per draw.
    void setFrameUniforms(const VariantProgram& vp, const Inputs& in,
                          const FrameState& frame) const;
    static void setMaterialUniforms(const VariantProgram& vp, GpuScene& gpuScene,
                                    const GpuPrimitive& primitive, const PhongVariant& features);
    static void bindMaterialTextures(const VariantProgram& vp, GpuScene& gpuScene,
                                     const Material& material, const PhongMaterial& phong,
                                     const PhongVariant& variant);
    static void setDrawUniforms(const VariantProgram& vp, const Inputs& in, const FrameState& frame,
                                const DrawItem& item);
    static void drawItem(const VariantProgram& vp, GpuScene& gpuScene, const DrawItem& item,
                         Outputs& out);

    ShaderLibrary& mShaders;
    std::map<uint64_t, VariantProgram> mPrograms;
    bool mBlendedRange = false;          // drawRange() is drawing the blended surfaces
    std::vector<PreparedDraw> mPrepared; // reused every frame
    GlBuffer mLightBuffer;
    size_t mLightCapacity = 0;
    GlBuffer mClusterBuffer;
    size_t mClusterCapacity = 0; // uints
    GlBuffer mSphereBuffer;      // LightClusters::spheres()
    size_t mSphereCapacity = 0;  // vec4s
    // Per 2D map: constant bias, near, far, 1 for a perspective (spot) map; phong.frag's
    // uShadowDepth, a uniform (not the light buffer) because the fragment stage reads it per map.
    glm::vec4 mShadowDepth[MAX_SHADOW_MAPS_2D];
};

} // namespace penumbra
