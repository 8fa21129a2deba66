#include "render/passes/ShadowPass.h"

#include "render/core/ShadowFrustum.h"
#include "render/gl/DebugGroup.h"

#include "shaders/common/bindings.glsl"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace penumbra {

namespace {

GlSampler makeComparisonSampler(GLint filter, const char* label) {
    GlSampler sampler = GlSampler::create();
    glSamplerParameteri(sampler.id(), GL_TEXTURE_MIN_FILTER, filter);
    glSamplerParameteri(sampler.id(), GL_TEXTURE_MAG_FILTER, filter);
    // Outside the map nothing was rendered: the border depth 1 compares as lit.
    glSamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(sampler.id(), GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    const float border[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glSamplerParameterfv(sampler.id(), GL_TEXTURE_BORDER_COLOR, border);
    // Hardware comparison (the source's GL_COMPARE_R_TO_TEXTURE with GL_LEQUAL, eq. 4.0).
    glSamplerParameteri(sampler.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(sampler.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    sampler.label(label);
    return sampler;
}

glm::mat4 toFloat(const glm::dmat4& m) {
    return glm::mat4(m);
}

// How far from the lookup point (in texels) the filter reads depth: hardware 2x2 reaches one
// texel, an NxN nearest grid N/2, Poisson its radius plus the bilinear texel.
double filterReach(const ShadowSettings& settings) {
    switch (settings.pcf) {
    case PcfMode::Hardware2x2:
        return 1.0;
    case PcfMode::Grid4:
        return 1.0;
    case PcfMode::Grid16:
        return 2.0;
    case PcfMode::Grid64:
        return 4.0;
    case PcfMode::Poisson:
        return settings.poissonRadius + 1.0;
    }
    return 1.0;
}

} // namespace

ShadowPass::ShadowPass(ShaderLibrary& shaders)
    : mShaders(shaders), mLinearSampler(makeComparisonSampler(GL_LINEAR, "shadow-linear")),
      mNearestSampler(makeComparisonSampler(GL_NEAREST, "shadow-nearest")) {}

ShadowPass::DepthMap& ShadowPass::map(std::vector<DepthMap>& maps, size_t slot, int size,
                                      bool cube) {
    if (maps.size() <= slot)
        maps.resize(slot + 1);
    DepthMap& depthMap = maps[slot];
    if (depthMap.size == size && depthMap.texture)
        return depthMap;
    depthMap = DepthMap{};
    depthMap.size = size;
    depthMap.texture = GlTexture::create(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D);
    depthMap.texture.label(cube ? "shadow-cube" : "shadow-2d");
    glTextureStorage2D(depthMap.texture.id(), 1, GL_DEPTH_COMPONENT24, size, size);
    for (int face = 0; face < (cube ? 6 : 1); ++face) {
        GlFramebuffer fbo = GlFramebuffer::create();
        if (cube)
            glNamedFramebufferTextureLayer(fbo.id(), GL_DEPTH_ATTACHMENT, depthMap.texture.id(), 0,
                                           face);
        else
            glNamedFramebufferTexture(fbo.id(), GL_DEPTH_ATTACHMENT, depthMap.texture.id(), 0);
        glNamedFramebufferDrawBuffer(fbo.id(), GL_NONE);
        glNamedFramebufferReadBuffer(fbo.id(), GL_NONE);
        depthMap.framebuffers.push_back(std::move(fbo));
    }
    return depthMap;
}

void ShadowPass::renderDepth(GpuScene& gpuScene, const DrawList& draws,
                             const glm::dmat4& lightViewProjection, GLuint fbo, int size) {
    const Program& opaque = mShaders.get("shadow_depth.vert", "shadow_depth.frag");
    const Program& cutout =
        mShaders.get("shadow_depth.vert", "shadow_depth.frag", {{"ALPHA_TEST", ""}});
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, size, size);
    const float one = 1.0f;
    glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
    for (const DrawItem& item : draws.items) {
        const GpuPrimitive& primitive = *item.primitive;
        const Material& material = gpuScene.material(primitive.material);
        const bool alphaTested = material.alphaMode != AlphaMode::Opaque;
        const Program& program = alphaTested ? cutout : opaque;
        program.use();
        program.set("uLightModelViewProjection", toFloat(lightViewProjection * item.world));
        if (alphaTested) {
            const TextureRef& base = material.baseColorTexture;
            const GLuint texture = base.valid() ? gpuScene.texture(base.texture, true) : 0;
            program.set("uBaseAlpha", material.baseColorFactor.a);
            program.set("uHasBaseColorTexture", texture != 0 ? 1 : 0);
            program.set("uBaseColorTexcoord", int(base.texCoord));
            program.set("uBaseColorTransform", base.transform.matrix());
            program.set("uHasColors", primitive.hasColors ? 1 : 0);
            // Blended surfaces cast where they are at least half opaque.
            program.set("uAlphaCutoff",
                        material.alphaMode == AlphaMode::Mask ? material.alphaCutoff : 0.5f);
            glBindTextureUnit(TEXTURE_BASE_COLOR, texture);
            glBindSampler(TEXTURE_BASE_COLOR, texture ? gpuScene.sampler(base.texture) : 0);
        }
        glBindVertexArray(primitive.vertexArray.id());
        if (primitive.indexed)
            glDrawElements(GL_TRIANGLES, primitive.elementCount, GL_UNSIGNED_INT, nullptr);
        else
            glDrawArrays(GL_TRIANGLES, 0, primitive.elementCount);
    }
}

ShadowPass::Outputs ShadowPass::execute(const Inputs& in) {
    DebugGroup group("Shadow Pass");
    Outputs out;
    out.shadows.resize(in.lights.size());
    out.sampler = in.settings.pcf == PcfMode::Hardware2x2 || in.settings.pcf == PcfMode::Poisson
                      ? mLinearSampler.id()
                      : mNearestSampler.id();
    if (!in.settings.enabled || in.draws.items.empty())
        return out;

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    // Both faces cast: single-sided glTF surfaces (planes, open meshes) must still shadow.
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    // Casters outside the light's depth range are clamped instead of clipped, so geometry
    // behind a directional light's near plane still casts.
    glEnable(GL_DEPTH_CLAMP);
    // Slope-scaled bias: pushes each depth away by a multiple of its slope and of the smallest
    // resolvable depth step.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(in.settings.slopeBias, in.settings.slopeBiasUnits);

    const glm::dmat4 fromRelative = in.frame.fromCameraRelative();
    const auto viewCorners = viewFrustumCorners(glm::inverse(in.frame.view), in.frame.projection,
                                                in.frame.nearPlane, in.frame.farPlane);
    size_t next2D = 0, nextCube = 0;
    for (size_t i = 0; i < in.lights.size(); ++i) {
        // An invalid id is the renderer's default light, which always casts.
        const LightId id = in.lightIds[i];
        if (id.valid() && !in.scene.lights[id.index()].castsShadows)
            continue;
        const PhongLight& phong = in.lights[i];
        const int size =
            std::clamp(in.settings.mapSizeFor(id.valid() ? id.index() : SIZE_MAX), 1, 8192);
        LightShadow& shadow = out.shadows[i];
        // A tap `reach` texels away reads a surface point up to reach * sin(angle) texels closer
        // to the light on a slope; lifting the receiver by normalOffset * reach texels along its
        // normal keeps every tap of the kernel in front of its own surface (normalOffset >= 1).
        const double texelOffset = in.settings.normalOffset * filterReach(in.settings);
        if (phong.type == LightType::Point) {
            if (nextCube >= MAX_SHADOW_CUBES) {
                ++out.droppedLights;
                continue;
            }
            const glm::dvec3 position(phong.position);
            glm::dvec2 range = depthRangeAround(position, in.draws.casterBounds);
            if (phong.range > 0.0f)
                range.y = std::min(range.y, double(phong.range));
            range.x = std::min(range.x, range.y * 0.5);
            const auto faces = cubeShadowFaces(position, range.x, range.y, size);
            DepthMap& depthMap = map(mCubes, nextCube, size, true);
            for (size_t face = 0; face < 6; ++face)
                renderDepth(in.gpuScene, in.draws, faces[face].viewProjection(),
                            depthMap.framebuffers[face].id(), size);
            shadow.slot = int(nextCube++);
            shadow.cube = true;
            shadow.normalOffset = float(texelOffset * faces[0].texelWorldSize);
            shadow.nearPlane = float(range.x);
            shadow.farPlane = float(range.y);
            out.cubes.push_back(depthMap.texture.id());
            continue;
        }
        if (next2D >= MAX_SHADOW_MAPS_2D) {
            ++out.droppedLights;
            continue;
        }
        ShadowProjection projection;
        if (phong.type == LightType::Directional) {
            projection = fitDirectionalShadow(-glm::dvec3(phong.position), in.draws.casterBounds,
                                              viewCorners, size);
        } else {
            const glm::dvec3 position(phong.position);
            glm::dvec2 range = depthRangeAround(position, in.draws.casterBounds);
            if (phong.range > 0.0f)
                range.y = std::min(range.y, double(phong.range));
            range.x = std::min(range.x, range.y * 0.5);
            projection =
                fitSpotShadow(position, phong.spotDirection, std::acos(double(phong.cosOuterCone)),
                              range.x, range.y, size);
        }
        DepthMap& depthMap = map(m2D, next2D, size, false);
        renderDepth(in.gpuScene, in.draws, projection.viewProjection(),
                    depthMap.framebuffers[0].id(), size);
        shadow.slot = int(next2D++);
        shadow.matrix = toFloat(projection.viewProjection() * fromRelative);
        shadow.normalOffset = float(texelOffset * projection.texelWorldSize);
        shadow.nearPlane = float(projection.nearPlane);
        shadow.farPlane = float(projection.farPlane);
        out.maps2D.push_back(depthMap.texture.id());
    }

    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_CLAMP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    return out;
}

} // namespace penumbra
