#pragma once
// Pass 1: depth-only renders from each shadow-casting light into depth textures sampled with
// hardware comparison. Directional and spot lights get a 2D map, point lights a cube map (six
// faces). Maps are kept between frames and reallocated only when their size changes.

#include "render/DrawList.h"
#include "render/core/FrameContext.h"
#include "render/core/RenderSettings.h"
#include "render/gl/GlHandle.h"
#include "render/gl/ShaderLibrary.h"

#include "scenegraph/PhongMapping.h"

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
    };
    struct Outputs {
        std::vector<LightShadow> shadows; // parallel to Inputs::lights
        std::vector<GLuint> maps2D;       // slot -> depth texture (GL_TEXTURE_2D)
        std::vector<GLuint> cubes;        // slot -> depth texture (GL_TEXTURE_CUBE_MAP)
        GLuint sampler = 0;               // comparison sampler for the PCF mode
        size_t droppedLights = 0;         // shadow casters beyond the slot limits
    };

    explicit ShadowPass(ShaderLibrary& shaders);
    Outputs execute(const Inputs& inputs);

private:
    struct DepthMap {
        GlTexture texture;
        std::vector<GlFramebuffer> framebuffers; // one, or six for a cube map
        int size = 0;
    };
    DepthMap& map(std::vector<DepthMap>& maps, size_t slot, int size, bool cube);
    void renderDepth(GpuScene& gpuScene, const DrawList& draws,
                     const glm::dmat4& lightViewProjection, GLuint fbo, int size);

    ShaderLibrary& mShaders;
    std::vector<DepthMap> m2D, mCubes;
    GlSampler mLinearSampler, mNearestSampler;
};

} // namespace penumbra
