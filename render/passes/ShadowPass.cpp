#include "render/passes/ShadowPass.h"

#include "render/core/ShadowFrustum.h"
#include "render/gl/DebugGroup.h"
#include "render/gl/TextureBytes.h"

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

// How far from the lookup point (in texels) the filter reads depth: one nearest tap half a
// texel, hardware 2x2 one texel, an NxN nearest grid N/2, Poisson its radius plus the bilinear
// texel.
double filterReach(const ShadowSettings& settings) {
    switch (settings.pcf) {
    case PcfMode::Nearest:
        return 0.5;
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

// A point or spot light's depth range: the casters' around its position, cut at the light's
// range (beyond it the light adds nothing), the near plane at most half the far one.
glm::dvec2 lightDepthRange(const PhongLight& light, const Aabb& casterBounds) {
    glm::dvec2 range = depthRangeAround(glm::dvec3(light.position), casterBounds);
    if (light.range > 0.0f)
        range.y = std::min(range.y, double(light.range));
    range.x = std::min(range.x, range.y * 0.5);
    return range;
}

// Does a sphere touch a box? (Distance from the centre to the box's nearest point.)
bool sphereTouchesBox(const glm::dvec3& centre, double radius, const Aabb& box) {
    const glm::dvec3 nearest = glm::clamp(centre, box.min, box.max);
    const glm::dvec3 d = centre - nearest;
    return glm::dot(d, d) <= radius * radius;
}

// Does a caster's world box lie wholly outside `reach`? An empty or non-finite box never does.
bool outsideBox(const Aabb& reach, const Aabb& bounds) {
    if (bounds.empty())
        return false;
    return glm::any(glm::lessThan(bounds.max, reach.min)) ||
           glm::any(glm::greaterThan(bounds.min, reach.max));
}

// Does a caster (model-space bounds) cover no texel of a light's map? True when its box's eight
// corners all lie beyond one side plane of the light's clip volume (x > w, x < -w, y > w,
// y < -w) or behind the light (w < 0): each is a half-space, so the whole box, and the
// primitive inside it, is clipped away. Depth clamping removes only the near and far planes.
// `farPlaneCulls` (cube faces): also beyond the far plane, with a margin far above float
// rounding: depth clamping would write it at the cleared depth 1, which changes no texel.
bool outsideLightClip(const glm::dmat4& modelToClip, const Aabb& bounds,
                      bool farPlaneCulls = false) {
    if (bounds.empty())
        return false;
    int outside[6] = {0, 0, 0, 0, 0, 0};
    for (int c = 0; c < 8; ++c) {
        const glm::dvec4 p = modelToClip * glm::dvec4(c & 1 ? bounds.max.x : bounds.min.x,
                                                      c & 2 ? bounds.max.y : bounds.min.y,
                                                      c & 4 ? bounds.max.z : bounds.min.z, 1.0);
        outside[0] += p.x > p.w;
        outside[1] += p.x < -p.w;
        outside[2] += p.y > p.w;
        outside[3] += p.y < -p.w;
        outside[4] += p.w < 0.0;
        outside[5] += farPlaneCulls && p.z > p.w * 1.001 && p.w > 0.0;
    }
    for (int count : outside) {
        if (count == 8)
            return true;
    }
    return false;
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
    const GLenum format = GL_DEPTH_COMPONENT24;
    depthMap = DepthMap{};
    depthMap.size = size;
    depthMap.bytes = size_t(size) * size_t(size) * (cube ? 6 : 1) * bytesPerTexel(format);
    depthMap.texture = GlTexture::create(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D);
    depthMap.texture.label(cube ? "shadow-cube" : "shadow-2d");
    glTextureStorage2D(depthMap.texture.id(), 1, format, size, size);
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

void ShadowPass::reserveCubeArray(size_t layers, int size) {
    if (mCubeArray.texture && mCubeArray.size == size && mCubeArray.layers.size() >= layers)
        return;
    const GLenum format = GL_DEPTH_COMPONENT24;
    mCubeArray = CubeArray{};
    mCubeArray.size = size;
    mCubeArray.bytes = size_t(size) * size_t(size) * 6 * layers * bytesPerTexel(format);
    mCubeArray.texture = GlTexture::create(GL_TEXTURE_CUBE_MAP_ARRAY);
    mCubeArray.texture.label("shadow-cube-array");
    glTextureStorage3D(mCubeArray.texture.id(), 1, format, size, size, GLsizei(6 * layers));
    mCubeArray.layers.resize(layers);
    for (size_t layer = 0; layer < layers; ++layer) {
        DepthMap& cube = mCubeArray.layers[layer];
        cube.size = size;
        for (int face = 0; face < 6; ++face) {
            GlFramebuffer fbo = GlFramebuffer::create();
            glNamedFramebufferTextureLayer(fbo.id(), GL_DEPTH_ATTACHMENT, mCubeArray.texture.id(),
                                           0, GLint(layer * 6) + face);
            glNamedFramebufferDrawBuffer(fbo.id(), GL_NONE);
            glNamedFramebufferReadBuffer(fbo.id(), GL_NONE);
            cube.framebuffers.push_back(std::move(fbo));
        }
    }
}

void ShadowPass::DepthUniforms::locate(const Program& program) {
    lightModelViewProjection = program.location("uLightModelViewProjection");
    baseAlpha = program.location("uBaseAlpha");
    hasBaseColorTexture = program.location("uHasBaseColorTexture");
    baseColorTexcoord = program.location("uBaseColorTexcoord");
    baseColorTransform = program.location("uBaseColorTransform");
    hasColors = program.location("uHasColors");
    alphaCutoff = program.location("uAlphaCutoff");
}

const ShadowPass::DepthProgram& ShadowPass::depthProgram(const DrawItem& item, bool alphaTested) {
    const int index = (item.skin.valid() ? 1 : 0) | (item.morphed ? 2 : 0) |
                      (item.instanceCount > 0 ? 4 : 0) | (alphaTested ? 8 : 0);
    DepthProgram& entry = mDepthPrograms[index];
    if (entry.program)
        return entry;
    std::vector<ShaderDefine> defines;
    if (index & 1)
        defines.push_back({"SKINNING", "1"});
    if (index & 2)
        defines.push_back({"MORPH_TARGETS", "1"});
    if (index & 4)
        defines.push_back({"INSTANCING", "1"});
    if (index & 8)
        defines.push_back({"ALPHA_TEST", ""});
    entry.program = &mShaders.get("shadow_depth.vert", "shadow_depth.frag", defines);
    entry.depth.locate(*entry.program);
    entry.uniforms.locate(entry.program->id());
    return entry;
}

void ShadowPass::renderDepth(GpuScene& gpuScene, const DrawList& draws,
                             const glm::dmat4& lightViewProjection, GLuint fbo, int size,
                             bool skipUnneededWork, const Aabb* cubeReach, glm::ivec2 tileOrigin) {
    ++mOut.depthRenders;
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(tileOrigin.x, tileOrigin.y, size, size);
    const float one = 1.0f;
    glClearNamedFramebufferfv(fbo, GL_DEPTH, 0, &one);
    // Opaque casters first, then the alpha-tested ones: one program switch at most. A depth-only
    // render keeps the nearest depth per texel whatever the draw order, so the map is the same.
    for (int pass = 0; pass < 2; ++pass) {
        for (const DrawItem& item : draws.items) {
            const GpuPrimitive& primitive = *item.primitive;
            if (!primitive.castsShadow())
                continue;
            const Material& material = gpuScene.material(primitive.material);
            const bool alphaTested = material.alphaMode != AlphaMode::Opaque;
            if (alphaTested != (pass == 1))
                continue;
            if (skipUnneededWork && cubeReach && outsideBox(*cubeReach, item.worldBounds))
                continue;
            const glm::dmat4 modelToClip = lightViewProjection * item.world;
            if (skipUnneededWork &&
                outsideLightClip(modelToClip, item.localBounds, cubeReach != nullptr))
                continue;
            const DepthProgram& entry = depthProgram(item, alphaTested);
            const Program& program = *entry.program;
            const DepthUniforms& u = entry.depth;
            if (&program != mCurrentProgram) {
                program.use();
                mCurrentProgram = &program;
                ++mOut.programSwitches;
            }
            const glm::mat4 matrix = toFloat(modelToClip);
            glUniformMatrix4fv(u.lightModelViewProjection, 1, GL_FALSE, glm::value_ptr(matrix));
            if (alphaTested) {
                const TextureRef& base = material.baseColorTexture;
                const GLuint texture = base.valid() ? gpuScene.texture(base.texture, true) : 0;
                const glm::mat3 transform = base.transform.matrix();
                glUniform1f(u.baseAlpha, material.baseColorFactor.a);
                glUniform1i(u.hasBaseColorTexture, texture != 0 ? 1 : 0);
                glUniform1i(u.baseColorTexcoord, int(base.texCoord));
                glUniformMatrix3fv(u.baseColorTransform, 1, GL_FALSE, glm::value_ptr(transform));
                glUniform1i(u.hasColors, primitive.hasColors ? 1 : 0);
                // Blended surfaces cast where they are at least half opaque.
                glUniform1f(u.alphaCutoff,
                            material.alphaMode == AlphaMode::Mask ? material.alphaCutoff : 0.5f);
                glBindTextureUnit(TEXTURE_BASE_COLOR, texture);
                glBindSampler(TEXTURE_BASE_COLOR, texture ? gpuScene.sampler(base.texture) : 0);
            }
            if (item.deformed()) {
                DeformationBuffers::bindDraw(program.id(), entry.uniforms, item, gpuScene);
                DeformationBuffers::draw(program.id(), entry.uniforms, item, false); // no culling
                ++mOut.draws;
                continue;
            }
            glBindVertexArray(primitive.vertexArray.id());
            if (primitive.indexed)
                glDrawElements(GL_TRIANGLES, primitive.elementCount, GL_UNSIGNED_INT, nullptr);
            else
                glDrawArrays(GL_TRIANGLES, 0, primitive.elementCount);
            ++mOut.draws;
        }
    }
}

ShadowPass::CascadeAtlas& ShadowPass::cascadeAtlas(int size, int count) {
    CascadeAtlas& atlas = mCascadeAtlas;
    if (atlas.texture && atlas.size == size && atlas.count == count)
        return atlas;
    const CascadeTile layout = cascadeTile(0, count);
    const GLenum format = GL_DEPTH_COMPONENT24;
    atlas = CascadeAtlas{};
    atlas.size = size;
    atlas.count = count;
    atlas.bytes = size_t(layout.columns) * size_t(layout.rows) * size_t(size) * size_t(size) *
                  bytesPerTexel(format);
    atlas.texture = GlTexture::create(GL_TEXTURE_2D);
    atlas.texture.label("shadow-cascades");
    glTextureStorage2D(atlas.texture.id(), 1, format, layout.columns * size, layout.rows * size);
    atlas.framebuffer = GlFramebuffer::create();
    glNamedFramebufferTexture(atlas.framebuffer.id(), GL_DEPTH_ATTACHMENT, atlas.texture.id(), 0);
    glNamedFramebufferDrawBuffer(atlas.framebuffer.id(), GL_NONE);
    glNamedFramebufferReadBuffer(atlas.framebuffer.id(), GL_NONE);
    return atlas;
}

CascadeLookup ShadowPass::renderCascades(const Inputs& in, const PhongLight& light, int size,
                                         double texelOffset, LightShadow& shadow) {
    const int count = std::clamp(in.settings.cascades, 1, kMaxShadowCascades);
    const glm::dmat4 cameraWorld = glm::inverse(in.frame.view);
    // Every tap of the filter around a point of the slice, moved by its normal offset, must
    // read inside the cascade's tile.
    const int margin = int(std::ceil(texelOffset + filterReach(in.settings)));
    const ShadowCascades cascades = fitShadowCascades(
        -glm::dvec3(light.position), in.draws.casterBounds, cameraWorld, in.frame.projection,
        in.frame.nearPlane, in.frame.farPlane, count, in.settings.cascadeSplitLambda, size, margin);
    CascadeAtlas& atlas = cascadeAtlas(size, count);
    bool render = !in.skipUnneededWork || !atlas.rendered;
    for (int c = 0; c < count; ++c) {
        const ShadowProjection& p = cascades.cascades[size_t(c)].projection;
        const MapKey key{
            p.viewProjection(),         p.nearPlane,      p.farPlane, in.settings.slopeBias,
            in.settings.slopeBiasUnits, mCasterGeneration};
        render = render || !(atlas.keys[size_t(c)] == key);
        atlas.keys[size_t(c)] = key;
    }
    atlas.rendered = true;
    ++(render ? mOut.mapsRendered : mOut.mapsReused);
    if (render) {
        // The viewport is the tile, so GL's clipping keeps each cascade's triangles inside it;
        // the scissor keeps renderDepth's clear there too.
        glEnable(GL_SCISSOR_TEST);
        for (int c = 0; c < count; ++c) {
            const CascadeTile tile = cascadeTile(c, count);
            const glm::ivec2 origin(tile.column * size, tile.row * size);
            glScissor(origin.x, origin.y, size, size);
            renderDepth(in.gpuScene, in.draws,
                        cascades.cascades[size_t(c)].projection.viewProjection(),
                        atlas.framebuffer.id(), size, in.skipUnneededWork, nullptr, origin);
        }
        glDisable(GL_SCISSOR_TEST);
    }
    const ShadowProjection& first = cascades.cascades[0].projection;
    // The main pass gets the light view (shared by the cascades) in shadow.matrix; each
    // cascade's offset and window are applied per fragment (shaders/common/shadow_cascades.glsl).
    shadow.matrix = toFloat(first.view * in.frame.fromCameraRelative());
    shadow.normalOffset = 0.0f;
    shadow.nearPlane = float(first.nearPlane);
    shadow.farPlane = float(first.farPlane);
    return cascadeLookup(cascades, texelOffset, -glm::dvec3(cameraWorld[2]));
}

size_t ShadowPass::allocatedBytes() const {
    size_t bytes = mCascadeAtlas.texture ? mCascadeAtlas.bytes : 0;
    for (const auto* maps : {&m2D, &mCubes}) {
        for (const DepthMap& depthMap : *maps)
            bytes += depthMap.texture ? depthMap.bytes : 0;
    }
    return bytes + (mCubeArray.texture ? mCubeArray.bytes : 0);
}

void ShadowPass::updateCasters(const DrawList& draws) {
    // Points and lines cast nothing: their moving changes no map.
    size_t caster = 0;
    bool same = true;
    for (const DrawItem& item : draws.items) {
        if (!item.primitive->castsShadow())
            continue;
        same = same && caster < mCasters.size() &&
               mCasters[caster] == CasterState{item.primitive, item.world, item.deformation};
        ++caster;
    }
    if (same && caster == mCasters.size())
        return;
    ++mCasterGeneration;
    mCasters.clear();
    for (const DrawItem& item : draws.items)
        if (item.primitive->castsShadow())
            mCasters.push_back({item.primitive, item.world, item.deformation});
}

bool ShadowPass::needsRender(DepthMap& depthMap, const MapKey& key, bool skipUnneededWork) {
    const bool reuse = skipUnneededWork && depthMap.rendered && depthMap.key == key;
    depthMap.rendered = true;
    depthMap.key = key;
    ++(reuse ? mOut.mapsReused : mOut.mapsRendered);
    return !reuse;
}

size_t ShadowPass::selectPointShadows(const Inputs& in, const Aabb& viewBounds) {
    mPointShadow.assign(in.lights.size(), 0);
    mPointCandidates.clear();
    for (size_t i = 0; i < in.lights.size(); ++i) {
        const LightId id = in.lightIds[i];
        const PhongLight& phong = in.lights[i];
        if (phong.type != LightType::Point ||
            (id.valid() && !in.scene.lights[id.index()].castsShadows))
            continue;
        // Beyond its range a light adds exactly nothing, as for the spot lights in
        // renderLightShadow().
        const glm::dvec3 position(phong.position);
        const bool visible = phong.range <= 0.0f ||
                             sphereTouchesBox(position, double(phong.range) * 1.01, viewBounds);
        if (in.skipUnneededWork && !visible) {
            ++mOut.culledLights;
            continue;
        }
        mPointCandidates.push_back({i, visible, glm::length(position - in.frame.cameraPosition)});
    }
    const size_t budget = size_t(std::max(in.settings.maxPointShadows, 0));
    if (mPointCandidates.size() > budget) {
        // Without --no-skip the invisible ones are already gone; with it they come last, so both
        // pick the same visible lights. std::sort: the key is unique (the light index).
        std::sort(mPointCandidates.begin(), mPointCandidates.end(),
                  [](const PointCandidate& a, const PointCandidate& b) {
                      if (a.visible != b.visible)
                          return a.visible;
                      if (a.distance != b.distance)
                          return a.distance < b.distance;
                      return a.light < b.light;
                  });
        mOut.droppedLights += mPointCandidates.size() - budget;
        mPointCandidates.resize(budget);
    }
    for (const PointCandidate& candidate : mPointCandidates)
        mPointShadow[candidate.light] = 1;
    return mPointCandidates.size();
}

const ShadowPass::Outputs& ShadowPass::execute(const Inputs& in) {
    DebugGroup group("Shadow Pass");
    // Last frame's outputs cleared, the comparison sampler of the PCF mode chosen.
    resetOutputs(in);
    if (!in.settings.enabled || in.draws.items.empty())
        return mOut;
    beginDepthState(in.settings);
    const ViewVolume view = viewVolume(in.frame);
    // Casters that moved invalidate every kept map (MapKey::casterGeneration).
    updateCasters(in.draws);
    if (in.deformation && in.draws.anyDeformed)
        in.deformation->bindFrame();
    // The point lights within the budget; more than MAX_SHADOW_CUBES share one cube-map array.
    const size_t pointShadows = selectPointShadows(in, view.bounds);
    const bool cubeArray = pointShadows > MAX_SHADOW_CUBES;
    if (cubeArray)
        prepareCubeArray(in, pointShadows);
    // With cascades the first casting directional light goes first, so it gets 2D slot 0.
    const size_t cascaded = cascadedLight(in);
    if (cascaded == SIZE_MAX && mCascadeAtlas.texture)
        mCascadeAtlas = CascadeAtlas{}; // cascades turned off: free the atlas
    // Each casting light's map (2D, cascade atlas or cube), in slot order.
    NextSlots next;
    for (size_t k = 0; k < in.lights.size(); ++k) {
        const size_t i = cascaded == SIZE_MAX ? k : k == 0 ? cascaded : k <= cascaded ? k - 1 : k;
        renderLightShadow(in, i, i == cascaded, view, cubeArray, next);
    }
    endDepthState();
    return mOut;
}

void ShadowPass::resetOutputs(const Inputs& in) {
    Outputs& out = mOut;
    out.shadows.assign(in.lights.size(), LightShadow{});
    out.maps2D.clear();
    out.cubes.clear();
    out.cubeArray = 0;
    out.cubeArrayLayers = 0;
    out.droppedLights = out.culledLights = 0;
    out.mapsRendered = out.mapsReused = out.depthRenders = out.draws = out.programSwitches = 0;
    out.cascades = CascadeLookup{};
    mCurrentProgram = nullptr;
    out.sampler = in.settings.pcf == PcfMode::Hardware2x2 || in.settings.pcf == PcfMode::Poisson
                      ? mLinearSampler.id()
                      : mNearestSampler.id();
}

void ShadowPass::beginDepthState(const ShadowSettings& settings) {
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
    glPolygonOffset(settings.slopeBias, settings.slopeBiasUnits);
}

void ShadowPass::endDepthState() {
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_DEPTH_CLAMP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

ShadowPass::ViewVolume ShadowPass::viewVolume(const FrameContext& frame) {
    ViewVolume view;
    view.corners = viewFrustumCorners(glm::inverse(frame.view), frame.projection, frame.nearPlane,
                                      frame.farPlane);
    for (const glm::dvec3& corner : view.corners)
        view.bounds.extend(corner);
    return view;
}

void ShadowPass::prepareCubeArray(const Inputs& in, size_t pointShadows) {
    // Every layer at the largest size any of the chosen lights asks for.
    int largest = 1;
    for (size_t i = 0; i < in.lights.size(); ++i) {
        const LightId id = in.lightIds[i];
        if (mPointShadow[i])
            largest = std::max(largest, in.settings.mapSizeFor(id.valid() ? id.index() : SIZE_MAX));
    }
    reserveCubeArray(pointShadows, std::clamp(largest, 1, 8192));
    mOut.cubeArray = mCubeArray.texture.id();
    mOut.cubeArrayLayers = pointShadows;
}

bool ShadowPass::castsShadows(const Inputs& in, size_t light) {
    // An invalid id is the renderer's default light, which always casts.
    const LightId id = in.lightIds[light];
    return !id.valid() || in.scene.lights[id.index()].castsShadows;
}

size_t ShadowPass::cascadedLight(const Inputs& in) {
    for (size_t i = 0; in.settings.cascades > 1 && i < in.lights.size(); ++i) {
        if (in.lights[i].type == LightType::Directional && castsShadows(in, i))
            return i;
    }
    return SIZE_MAX;
}

void ShadowPass::renderLightShadow(const Inputs& in, size_t i, bool cascaded,
                                   const ViewVolume& view, bool cubeArray, NextSlots& next) {
    if (!castsShadows(in, i))
        return;
    const PhongLight& phong = in.lights[i];
    // Point lights: selectPointShadows() chose them (and counted the rest).
    if (phong.type == LightType::Point && !mPointShadow[i])
        return;
    // Beyond its range a light adds exactly nothing (the range window is 0 there), so one
    // whose range sphere misses the view frustum's bounds shadows no visible pixel. The
    // sphere grows by 1% so float rounding in the shader cannot light a pixel the test
    // called unlit.
    if (in.skipUnneededWork && phong.type == LightType::Spot && phong.range > 0.0f &&
        !sphereTouchesBox(glm::dvec3(phong.position), double(phong.range) * 1.01, view.bounds)) {
        ++mOut.culledLights;
        return;
    }
    const LightId id = in.lightIds[i];
    const int size =
        std::clamp(in.settings.mapSizeFor(id.valid() ? id.index() : SIZE_MAX), 1, 8192);
    LightShadow& shadow = mOut.shadows[i];
    // A tap `reach` texels away reads a surface point up to reach * sin(angle) texels closer
    // to the light on a slope; lifting the receiver by normalOffset * reach texels along its
    // normal keeps every tap of the kernel in front of its own surface (normalOffset >= 1).
    const double texelOffset = in.settings.normalOffset * filterReach(in.settings);
    if (phong.type == LightType::Point) {
        renderCubeShadow(in, phong, size, texelOffset, cubeArray, next.cube++, shadow);
        return;
    }
    if (next.map2D >= MAX_SHADOW_MAPS_2D) {
        ++mOut.droppedLights;
        return;
    }
    if (cascaded) {
        mOut.cascades = renderCascades(in, phong, size, texelOffset, shadow);
        shadow.slot = int(next.map2D++);
        mOut.maps2D.push_back(mCascadeAtlas.texture.id());
        return;
    }
    render2DShadow(in, phong, size, texelOffset, view, next.map2D++, shadow);
}

void ShadowPass::renderCubeShadow(const Inputs& in, const PhongLight& phong, int size,
                                  double texelOffset, bool cubeArray, size_t slot,
                                  LightShadow& shadow) {
    const glm::dvec3 position(phong.position);
    const glm::dvec2 range = lightDepthRange(phong, in.draws.casterBounds);
    const int faceSize = cubeArray ? mCubeArray.size : size;
    const auto faces = cubeShadowFaces(position, range.x, range.y, faceSize);
    DepthMap& depthMap = cubeArray ? mCubeArray.layers[slot] : map(mCubes, slot, size, true);
    const MapKey key{faces[0].viewProjection(),  range.x,          range.y, in.settings.slopeBias,
                     in.settings.slopeBiasUnits, mCasterGeneration};
    if (needsRender(depthMap, key, in.skipUnneededWork)) {
        // The six faces fill the cube of half-side far around the light (with a margin).
        const glm::dvec3 reach(range.y * 1.01);
        const Aabb cubeReach{position - reach, position + reach};
        for (size_t face = 0; face < 6; ++face)
            renderDepth(in.gpuScene, in.draws, faces[face].viewProjection(),
                        depthMap.framebuffers[face].id(), faceSize, in.skipUnneededWork,
                        &cubeReach);
    }
    shadow.slot = int(slot);
    shadow.cube = true;
    shadow.normalOffset = float(texelOffset * faces[0].texelWorldSize);
    shadow.nearPlane = float(range.x);
    shadow.farPlane = float(range.y);
    if (!cubeArray)
        mOut.cubes.push_back(depthMap.texture.id());
}

void ShadowPass::render2DShadow(const Inputs& in, const PhongLight& phong, int size,
                                double texelOffset, const ViewVolume& view, size_t slot,
                                LightShadow& shadow) {
    ShadowProjection projection;
    if (phong.type == LightType::Directional) {
        projection = fitDirectionalShadow(-glm::dvec3(phong.position), in.draws.casterBounds,
                                          view.corners, size);
    } else {
        const glm::dvec2 range = lightDepthRange(phong, in.draws.casterBounds);
        projection = fitSpotShadow(glm::dvec3(phong.position), phong.spotDirection,
                                   std::acos(double(phong.cosOuterCone)), range.x, range.y, size);
    }
    DepthMap& depthMap = map(m2D, slot, size, false);
    const MapKey key{projection.viewProjection(), projection.nearPlane,       projection.farPlane,
                     in.settings.slopeBias,       in.settings.slopeBiasUnits, mCasterGeneration};
    if (needsRender(depthMap, key, in.skipUnneededWork))
        renderDepth(in.gpuScene, in.draws, projection.viewProjection(),
                    depthMap.framebuffers[0].id(), size, in.skipUnneededWork);
    shadow.slot = int(slot);
    shadow.matrix = toFloat(projection.viewProjection() * in.frame.fromCameraRelative());
    shadow.normalOffset = float(texelOffset * projection.texelWorldSize);
    shadow.nearPlane = float(projection.nearPlane);
    shadow.farPlane = float(projection.farPlane);
    mOut.maps2D.push_back(depthMap.texture.id());
}

} // namespace penumbra
