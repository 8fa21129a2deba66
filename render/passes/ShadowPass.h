#pragma once
// Pass 1: depth-only renders from each shadow-casting light into depth textures sampled with
// hardware comparison. Directional and spot lights get a 2D map, point lights a cube map (six
// faces). Maps are kept between frames and reallocated only when their size changes.
//
// Work skipping (Inputs::skipUnneededWork): a point or spot light whose range sphere misses
// the camera's view frustum lights no visible pixel, so it gets no map (its shadow cannot fall
// on anything visible); a map whose light projection, size, bias state and casters are all
// the same as when it was last rendered is reused as it is (the render would write the same
// depths); a caster whose bounds lie outside a map's clip volume is not drawn into it. All
// three leave the image bit for bit what a full shadow pass gives.
//
// Cascades (ShadowSettings::cascades > 1): the first casting directional light gets 2D slot 0,
// a depth atlas with one tile per cascade (render/core/ShadowCascades.h), each tile rendered with
// the casters that reach it; the main pass picks the tile by view depth (Outputs::cascades).

#include "render/DeformationBuffers.h"
#include "render/DrawList.h"
#include "render/core/FrameContext.h"
#include "render/core/RenderSettings.h"
#include "render/core/ShadowCascades.h"
#include "render/gl/GlHandle.h"
#include "render/gl/ShaderLibrary.h"

#include "scenegraph/PhongMapping.h"

#include <array>
#include <cstdint>
#include <vector>

namespace penumbra {

// The shadow of one light as the main pass needs it.
struct LightShadow {
    int slot = -1; // index into the 2D or cube slots; -1: unshadowed
    bool cube = false;
    glm::mat4 matrix{1.0f};    // camera-relative world -> light clip (2D maps)
    float normalOffset = 0.0f; // world units (directional) or per unit distance (spot, point)
    float nearPlane = 0.0f, farPlane = 0.0f;
};

class ShadowPass {
public:
    struct Inputs {
        const Scene& scene;
        GpuScene& gpuScene; // materials and base colour textures for alpha-tested casters
        const DrawList& draws;
        const FrameContext& frame;
        const ShadowSettings& settings;
        // The scene's lights in lightNodes() order, already mapped to Phong state (world).
        const std::vector<PhongLight>& lights;
        const std::vector<LightId>& lightIds;
        bool skipUnneededWork = true;
        // The frame's joint matrices and morph weights; null when no item is deformed.
        const DeformationBuffers* deformation = nullptr;
    };
    struct Outputs {
        std::vector<LightShadow> shadows;        // parallel to Inputs::lights
        std::vector<GLuint> maps2D;              // slot -> depth texture (GL_TEXTURE_2D)
        std::vector<GLuint> cubes;               // slot -> depth texture (GL_TEXTURE_CUBE_MAP)
        GLuint sampler = 0;                      // comparison sampler for the PCF mode
        size_t droppedLights = 0;                // shadow casters beyond the slot limits
        size_t culledLights = 0;                 // casting lights that light nothing visible
        size_t mapsRendered = 0, mapsReused = 0; // a cube map counts once
        size_t depthRenders = 0;                 // 2D maps plus cube faces rendered
        size_t draws = 0;
        size_t programSwitches = 0;
        // The cascaded directional light's lookup (its map is maps2D[0], an atlas); count 0: no
        // light is cascaded this frame.
        CascadeLookup cascades;
    };

    explicit ShadowPass(ShaderLibrary& shaders);
    // The outputs live in the pass (storage reused every frame) until the next execute().
    const Outputs& execute(const Inputs& inputs);
    // Forget what the kept maps hold (a new scene upload): the next frame renders them all.
    void invalidate() { ++mCasterGeneration; }
    // GPU memory of the depth maps currently allocated.
    size_t allocatedBytes() const;

private:
    // What a map's depths depend on; equal keys render equal maps.
    struct MapKey {
        glm::dmat4 viewProjection{0.0}; // a cube map's first face (the rest follow from it)
        double nearPlane = 0.0, farPlane = 0.0;
        float slopeBias = 0.0f, slopeBiasUnits = 0.0f;
        uint64_t casterGeneration = 0;
        bool operator==(const MapKey&) const = default;
    };
    struct DepthMap {
        GlTexture texture;
        std::vector<GlFramebuffer> framebuffers; // one, or six for a cube map
        int size = 0;
        size_t bytes = 0;
        bool rendered = false; // `key` describes what it holds
        MapKey key;
    };
    // The cascaded light's atlas: tiles of `size` texels, cascadeTile()'s layout.
    struct CascadeAtlas {
        GlTexture texture;
        GlFramebuffer framebuffer;
        int size = 0, count = 0;
        size_t bytes = 0;
        bool rendered = false;
        std::array<MapKey, kMaxShadowCascades> keys; // per cascade, as for a map
    };
    struct CasterState {
        const GpuPrimitive* primitive;
        glm::dmat4 world;
        uint64_t deformation; // DrawItem::deformation: the pose the caster had
        bool operator==(const CasterState&) const = default;
    };
    // The depth program of a deformed caster (skinning, morph, instancing, alpha test), built on
    // first use, with its deformation uniforms.
    struct DeformedProgram {
        const Program* program = nullptr;
        DeformationBuffers::Uniforms uniforms;
    };
    const DeformedProgram& deformedProgram(const DrawItem& item, bool alphaTested);
    DepthMap& map(std::vector<DepthMap>& maps, size_t slot, int size, bool cube);
    // True when the map must be (re)rendered for `key`; records the key.
    bool needsRender(DepthMap& depthMap, const MapKey& key, bool skipUnneededWork);
    void updateCasters(const DrawList& draws);
    // Draws every caster into one map (or cube face); with skipUnneededWork only those whose
    // bounds reach the light's clip volume. `tileOrigin`: the viewport's corner in the
    // framebuffer (a cascade's tile of the atlas; the caller scissors the clear to the tile).
    void renderDepth(GpuScene& gpuScene, const DrawList& draws,
                     const glm::dmat4& lightViewProjection, GLuint fbo, int size,
                     bool skipUnneededWork, glm::ivec2 tileOrigin = glm::ivec2(0));
    // Renders the cascades of `light` into the atlas; returns the lookup and fills `shadow`.
    CascadeLookup renderCascades(const Inputs& inputs, const PhongLight& light, int size,
                                 double texelOffset, LightShadow& shadow);
    CascadeAtlas& cascadeAtlas(int size, int count);

    ShaderLibrary& mShaders;
    std::vector<DepthMap> m2D, mCubes;
    CascadeAtlas mCascadeAtlas;
    GlSampler mLinearSampler, mNearestSampler;
    Outputs mOut;
    std::vector<CasterState> mCasters; // the draw list's casters as of mCasterGeneration
    uint64_t mCasterGeneration = 1;
    const Program* mCurrentProgram = nullptr;
    DeformedProgram mDeformedPrograms[16];
};

} // namespace penumbra
