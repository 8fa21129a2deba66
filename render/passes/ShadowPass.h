#pragma once
// Pass 1: depth-only renders from each shadow-casting light into depth textures sampled with
// hardware comparison. Directional and spot lights get a 2D map, point lights a cube map (six
// faces). Maps are kept between frames and reallocated only when their size changes.
//
// Point lights: at most ShadowSettings::maxPointShadows of them cast per frame. When more cast,
// those that light something visible (range sphere against the view, as below) come first, then
// the nearest the camera, then the lower light index: the same lights every frame while the
// camera and lights stand still. Up to MAX_SHADOW_CUBES (4) shadowed point lights keep one
// cube texture each at its own size; with more, every one is a layer of one cube-map array
// (one texture unit for all), all at the largest size any of them asks for.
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
//
// Reads: the draw list (casters, their bounds and poses), the lights, the GPU scene's base
// colour textures (alpha-tested casters), the joint matrices and morph weights.
// Writes: the depth maps it owns (2D maps, the cascade atlas, cubes or the cube array), named in
// Outputs with each light's slot and matrix.

#include "render/DeformationBuffers.h"
#include "render/DrawList.h"
#include "render/core/FrameContext.h"
#include "render/core/LightShadow.h"
#include "render/core/RenderSettings.h"
#include "render/core/ShadowCascades.h"
#include "render/gl/GlHandle.h"
#include "render/gl/ShaderLibrary.h"

#include "scenegraph/PhongMapping.h"

#include <array>
#include <cstdint>
#include <vector>

namespace penumbra {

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
        std::vector<LightShadow> shadows; // parallel to Inputs::lights
        std::vector<GLuint> maps2D;       // slot -> depth texture (GL_TEXTURE_2D)
        std::vector<GLuint> cubes;        // slot -> depth texture (GL_TEXTURE_CUBE_MAP)
        // More than MAX_SHADOW_CUBES point shadows: all in this GL_TEXTURE_CUBE_MAP_ARRAY (slot
        // = layer) and `cubes` is empty.
        GLuint cubeArray = 0;
        size_t cubeArrayLayers = 0;
        GLuint sampler = 0;                      // comparison sampler for the PCF mode
        size_t droppedLights = 0;                // casters past the slot limits or the budget
        size_t culledLights = 0;                 // casting lights that light nothing visible
        size_t mapsRendered = 0, mapsReused = 0; // a cube map counts once
        size_t depthRenders = 0;                 // 2D maps plus cube faces rendered
        size_t draws = 0;
        size_t programSwitches = 0;
        // The cascaded directional light's lookup (its map is maps2D[0], an atlas); count 0: no
        // light is cascaded this frame.
        CascadeLookup cascades;

        size_t cubeCount() const { return cubeArray ? cubeArrayLayers : cubes.size(); }
    };

    explicit ShadowPass(ShaderLibrary& shaders);
    // A reference, where the other passes return their Outputs by value: its vectors live in
    // the pass, their storage reused every frame (a steady frame allocates nothing), and stay
    // valid until the next execute().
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
    // Every shadowed point light's cube when there are more than MAX_SHADOW_CUBES. Grows only
    // (a frame with fewer lights keeps the layers), so lights that come and go do not reallocate.
    struct CubeArray {
        GlTexture texture;
        int size = 0;
        size_t bytes = 0;
        std::vector<DepthMap> layers; // each: its six faces' framebuffers and what it holds
    };
    // A casting point light, for the budget (maxPointShadows).
    struct PointCandidate {
        size_t light;    // index into Inputs::lights
        bool visible;    // its range sphere reaches the view
        double distance; // from the camera
    };
    struct CasterState {
        const GpuPrimitive* primitive;
        glm::dmat4 world;
        uint64_t deformation; // DrawItem::deformation: the pose the caster had
        bool operator==(const CasterState&) const = default;
    };
    // A depth program's per-draw uniforms, located once per program rather than per draw.
    struct DepthUniforms {
        GLint lightModelViewProjection = -1;
        // alpha-tested casters
        GLint baseAlpha = -1, hasBaseColorTexture = -1, baseColorTexcoord = -1,
              baseColorTransform = -1, hasColors = -1, alphaCutoff = -1;
        void locate(const Program& program);
    };
    // The depth program of a caster (skinning, morph, instancing, alpha test, or none of them),
    // built on first use, with its uniform locations.
    struct DepthProgram {
        const Program* program = nullptr;
        DepthUniforms depth;
        DeformationBuffers::Uniforms uniforms; // deformed casters
    };
    // The camera's view frustum: its corners (directional maps are fitted to them) and their
    // box (lights whose range misses it are culled).
    struct ViewVolume {
        std::array<glm::dvec3, 8> corners;
        Aabb bounds;
    };
    // The next free 2D and cube slot while execute() walks the lights.
    struct NextSlots {
        size_t map2D = 0, cube = 0;
    };
    // The steps of execute(), in order.
    void resetOutputs(const Inputs& in);
    static void beginDepthState(const ShadowSettings& settings);
    static void endDepthState();
    static ViewVolume viewVolume(const FrameContext& frame);
    void prepareCubeArray(const Inputs& in, size_t pointShadows);
    static bool castsShadows(const Inputs& in, size_t light);
    // The light whose map is the cascade atlas (SIZE_MAX: none this frame).
    static size_t cascadedLight(const Inputs& in);
    // Light i's map, or why it has none (not casting, culled, dropped); fills mOut.shadows[i].
    void renderLightShadow(const Inputs& in, size_t i, bool cascaded, const ViewVolume& view,
                           bool cubeArray, NextSlots& next);
    void renderCubeShadow(const Inputs& in, const PhongLight& phong, int size, double texelOffset,
                          bool cubeArray, size_t slot, LightShadow& shadow);
    void render2DShadow(const Inputs& in, const PhongLight& phong, int size, double texelOffset,
                        const ViewVolume& view, size_t slot, LightShadow& shadow);

    const DepthProgram& depthProgram(const DrawItem& item, bool alphaTested);
    DepthMap& map(std::vector<DepthMap>& maps, size_t slot, int size, bool cube);
    // Makes the cube array hold `layers` cubes of `size`; reallocating forgets what it held.
    void reserveCubeArray(size_t layers, int size);
    // Marks in mPointShadow the point lights that get a cube this frame (the budget policy
    // above); counts the culled and dropped ones. Returns how many.
    size_t selectPointShadows(const Inputs& in, const Aabb& viewBounds);
    // True when the map must be (re)rendered for `key`; records the key.
    bool needsRender(DepthMap& depthMap, const MapKey& key, bool skipUnneededWork);
    void updateCasters(const DrawList& draws);
    // Draws every caster into one map (or cube face); with skipUnneededWork only those whose
    // bounds reach the light's clip volume. `cubeReach` (cube faces): the box around the light
    // that the six faces' frusta fill, out to the far plane; casters outside it, or past this
    // face's far plane, would only write the cleared depth 1 and are skipped too. `tileOrigin`:
    // the viewport's corner in the framebuffer (a cascade's tile of the atlas; the caller
    // scissors the clear to the tile).
    void renderDepth(GpuScene& gpuScene, const DrawList& draws,
                     const glm::dmat4& lightViewProjection, GLuint fbo, int size,
                     bool skipUnneededWork, const Aabb* cubeReach = nullptr,
                     glm::ivec2 tileOrigin = glm::ivec2(0));
    // Renders the cascades of `light` into the atlas; returns the lookup and fills `shadow`.
    CascadeLookup renderCascades(const Inputs& inputs, const PhongLight& light, int size,
                                 double texelOffset, LightShadow& shadow);
    CascadeAtlas& cascadeAtlas(int size, int count);

    ShaderLibrary& mShaders;
    std::vector<DepthMap> m2D, mCubes;
    CascadeAtlas mCascadeAtlas;
    CubeArray mCubeArray;
    std::vector<PointCandidate> mPointCandidates; // scratch, kept for its capacity
    std::vector<char> mPointShadow;               // per light: gets a cube this frame
    GlSampler mLinearSampler, mNearestSampler;
    Outputs mOut;
    std::vector<CasterState> mCasters; // the draw list's casters as of mCasterGeneration
    uint64_t mCasterGeneration = 1;
    const Program* mCurrentProgram = nullptr;
    DepthProgram mDepthPrograms[16];
};

} // namespace penumbra
