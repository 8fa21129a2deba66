#include "render/passes/ForwardPhongPass.h"

#include "render/gl/DebugGroup.h"
#include "render/passes/DisplayPass.h"
#include "render/passes/MaterialLayerUniforms.h"

#include "render/ShaderConstants.h"
#include "shaders/common/bindings.glsl"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace penumbra {

namespace {

// The inverse transpose of the model's 3x3 (normals stay perpendicular under shear and
// non-uniform scale), divided by its largest entry: the shader normalises anyway, and scales of
// 1e-6 or 1e6 would otherwise push the squared length past float's range.
glm::mat3 normalMatrix(const glm::dmat4& world) {
    const glm::dmat3 m = glm::transpose(glm::inverse(glm::dmat3(world)));
    double largest = 0.0;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            largest = std::max(largest, std::abs(m[c][r]));
    return glm::mat3(largest > 0.0 ? m / largest : m);
}

// The GL texture of a slot, 0 when the material has none or its image was not decoded.
GLuint slotTexture(GpuScene& gpuScene, const TextureRef& ref, bool srgb) {
    return ref.valid() ? gpuScene.texture(ref.texture, srgb) : 0;
}

// One texture slot of a material: its texcoord set and transform uniforms, its texture and
// sampler on `unit`.
void bindSlot(GpuScene& gpuScene, GLuint program, GLint texcoord, GLint transform,
              const TextureRef& ref, GLuint unit, bool srgb) {
    glProgramUniform1i(program, texcoord, int(ref.texCoord));
    glProgramUniformMatrix3fv(program, transform, 1, GL_FALSE,
                              glm::value_ptr(ref.transform.matrix()));
    glBindTextureUnit(unit, slotTexture(gpuScene, ref, srgb));
    glBindSampler(unit, gpuScene.sampler(ref.texture));
}

} // namespace

PhongVariant ForwardPhongPass::frameVariant(const Inputs& in) {
    PhongVariant frame;
    for (const GpuLight& light : in.lights) {
        const int type = int(light.cone.w);
        frame.flags |= type == LIGHT_DIRECTIONAL ? PhongVariant::DirectionalLights
                       : type == LIGHT_POINT     ? PhongVariant::PointLights
                                                 : PhongVariant::SpotLights;
    }
    if (in.lights.size() <= size_t(PhongVariant::kMaxConstantLights))
        frame.constantLights = int(in.lights.size());
    frame.shadowMaps2D = int(in.shadows.maps2D.size());
    frame.shadowCubes = int(in.shadows.cubeCount());
    if (in.shadows.cubeArray)
        frame.flags |= PhongVariant::ShadowCubeArray;
    if (in.shadows.cascades.count > 1)
        frame.shadowCascades = in.shadows.cascades.count;
    frame.pcf = in.settings.shadows.pcf;
    if (in.shutterMotion)
        frame.flags |= PhongVariant::ShutterVelocity;
    if (in.settings.shadowFactorOutput)
        frame.flags |= PhongVariant::ShadowFactorOutput;
    if (in.settings.shadows.adaptivePcf)
        frame.flags |= PhongVariant::AdaptivePcf;
    if (in.toDisplay) {
        frame.flags |= PhongVariant::DisplayOutput;
        frame.toneMapping = in.settings.toneMapping;
    }
    if (in.clusters)
        frame.flags |= PhongVariant::ClusteredLights;
    if (in.settings.specularLobes == 2)
        frame.flags |= PhongVariant::SpecularTail;
    return frame;
}

PhongVariant ForwardPhongPass::variantFor(GpuScene& gpuScene, const GpuPrimitive& primitive,
                                          const PhongVariant& frame) {
    const Material& material = gpuScene.material(primitive.material);
    PhongVariant variant = frame;
    if (slotTexture(gpuScene, material.baseColorTexture, true))
        variant.flags |= PhongVariant::BaseColorTexture;
    if (slotTexture(gpuScene, material.emissiveTexture, true))
        variant.flags |= PhongVariant::EmissiveTexture;
    // Normal maps need tangents; without them the interpolated normal is used.
    if (primitive.hasTangents && slotTexture(gpuScene, material.normalTexture, false))
        variant.flags |= PhongVariant::NormalMap;
    if (slotTexture(gpuScene, material.metallicRoughnessTexture, false))
        variant.flags |= PhongVariant::MetallicRoughnessTexture;
    if (slotTexture(gpuScene, material.occlusionTexture, false))
        variant.flags |= PhongVariant::OcclusionTexture;
    if (slotTexture(gpuScene, material.specularTexture, false))
        variant.flags |= PhongVariant::SpecularTexture;
    if (slotTexture(gpuScene, material.specularColorTexture, true))
        variant.flags |= PhongVariant::SpecularColorTexture;
    if (primitive.hasColors)
        variant.flags |= PhongVariant::VertexColors;
    if (material.alphaMode == AlphaMode::Mask)
        variant.flags |= PhongVariant::AlphaMask;
    if (material.alphaMode == AlphaMode::Blend)
        variant.flags |= PhongVariant::AlphaBlend;
    if (material.unlit)
        variant.flags |= PhongVariant::Unlit;
    if (material.doubleSided)
        variant.flags |= PhongVariant::DoubleSided;
    if (primitive.mode != PrimitiveMode::Triangles)
        variant.flags |= PhongVariant::PointsAndLines;
    variant.flags |= materialLayerFlags(gpuScene, material, primitive.hasTangents);
    return variant.normalized();
}

PhongVariant ForwardPhongPass::variantFor(GpuScene& gpuScene, const DrawItem& item,
                                          const PhongVariant& frame) {
    PhongVariant variant = variantFor(gpuScene, *item.primitive, frame);
    variant.flags |= deformationFlags(item);
    return variant;
}

uint32_t ForwardPhongPass::deformationFlags(const DrawItem& item) {
    uint32_t flags = 0;
    if (item.skin.valid())
        flags |= PhongVariant::Skinning;
    if (item.morphed)
        flags |= PhongVariant::MorphTargets;
    if (item.instanceCount > 0)
        flags |= PhongVariant::Instancing;
    return flags;
}

const ForwardPhongPass::VariantProgram&
ForwardPhongPass::variantProgram(const PhongVariant& variant) {
    const uint64_t key = variant.key();
    if (auto found = mPrograms.find(key); found != mPrograms.end())
        return found->second;
    VariantProgram entry;
    entry.program = &mShaders.get("phong.vert", "phong.frag", variant.defines());
    const Program& p = *entry.program;
    entry.model = p.location("uModel");
    entry.normalMatrix = p.location("uNormalMatrix");
    entry.previousModelViewProjection = p.location("uPreviousModelViewProjection");
    entry.closeModelViewProjection = p.location("uCloseModelViewProjection");
    entry.viewProjection = p.location("uViewProjection");
    entry.ambient = p.location("uMaterialAmbient");
    entry.diffuse = p.location("uMaterialDiffuse");
    entry.specular = p.location("uMaterialSpecular");
    entry.emission = p.location("uMaterialEmission");
    entry.shininess = p.location("uShininess");
    entry.alphaCutoff = p.location("uAlphaCutoff");
    entry.baseTexcoord = p.location("uBaseColorSlot.texcoord");
    entry.baseTransform = p.location("uBaseColorSlot.transform");
    entry.emissiveTexcoord = p.location("uEmissiveSlot.texcoord");
    entry.emissiveTransform = p.location("uEmissiveSlot.transform");
    entry.normalTexcoord = p.location("uNormalSlot.texcoord");
    entry.normalTransform = p.location("uNormalSlot.transform");
    entry.normalScale = p.location("uNormalScale");
    entry.metallicRoughnessTexcoord = p.location("uMetallicRoughnessSlot.texcoord");
    entry.metallicRoughnessTransform = p.location("uMetallicRoughnessSlot.transform");
    entry.metallicFactor = p.location("uMetallicFactor");
    entry.roughnessFactor = p.location("uRoughnessFactor");
    entry.dielectricSpecular = p.location("uDielectricSpecular");
    entry.diffuseWeight = p.location("uDiffuseWeight");
    entry.baseColorFactor = p.location("uBaseColorFactor");
    entry.occlusionTexcoord = p.location("uOcclusionSlot.texcoord");
    entry.occlusionTransform = p.location("uOcclusionSlot.transform");
    entry.occlusionStrength = p.location("uOcclusionStrength");
    entry.specularTexcoord = p.location("uSpecularSlot.texcoord");
    entry.specularTransform = p.location("uSpecularSlot.transform");
    entry.specularColorTexcoord = p.location("uSpecularColorSlot.texcoord");
    entry.specularColorTransform = p.location("uSpecularColorSlot.transform");
    entry.iorF0 = p.location("uIorF0");
    entry.specularFactor = p.location("uSpecularFactor");
    entry.specularColorFactor = p.location("uSpecularColorFactor");
    entry.sceneAmbient = p.location("uSceneAmbient");
    entry.lightCount = p.location("uLightCount");
    entry.linearSpotRamp = p.location("uLinearSpotRamp");
    entry.poissonRadius = p.location("uPoissonRadius");
    entry.shadowDepth = p.location("uShadowDepth");
    entry.cascadeSplits = p.location("uCascadeSplits");
    entry.cascadeAtlas = p.location("uCascadeAtlas");
    entry.cascadeNormalOffsets = p.location("uCascadeNormalOffsets");
    entry.cascadeDepth = p.location("uCascadeDepth");
    entry.cascadeViewForward = p.location("uCascadeViewForward");
    entry.cascadeLightRotation = p.location("uCascadeLightRotation");
    entry.exposure = p.location("uExposure");
    entry.clusterGrid = p.location("uClusterGrid");
    entry.clusterTile = p.location("uClusterTile");
    entry.clusterDepth = p.location("uClusterDepth");
    entry.viewForward = p.location("uViewForward");
    entry.globalLightCount = p.location("uGlobalLightCount");
    entry.deformation.locate(p.id());
    entry.layers.locate(p.id());
    return mPrograms.emplace(key, entry).first->second;
}

ForwardPhongPass::Outputs ForwardPhongPass::execute(const Inputs& in) {
    DebugGroup group("Forward Phong Pass");
    // The lights (and their clustered lists) into shader storage buffers sized to the scene.
    uploadLights(in);
    // The shadow pass's maps on the units phong.frag samples.
    bindShadowMaps(in.shadows);
    // What every draw shares: the variant's frame part, matrices, the 2D maps' depth ranges.
    const FrameState frame = frameState(in);
    // A cleared target and the depth test that front-to-back opaque draws want.
    Outputs out = clearTargets(in);
    // Each visible draw's variant, the opaque ones sorted (prepareDraws()).
    const size_t firstBlended = prepareDraws(in, frame.features);
    if (in.deformation && in.draws.anyDeformed)
        in.deformation->bindFrame();

    BoundState bound;
    // Opaque and mask draws write colour, velocity and depth.
    drawRange(in, frame, 0, firstBlended, bound, out);
    if (firstBlended < mPrepared.size()) {
        // Blended primitives: colour blends over, depth and velocity stay the opaque ones'.
        glEnablei(GL_BLEND, 0);
        glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                             GL_ONE_MINUS_SRC_ALPHA);
        mBlendedRange = true;
        glDepthMask(GL_FALSE);
        glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        glColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); // factors of the opaque
        drawRange(in, frame, firstBlended, mPrepared.size(), bound, out);
        mBlendedRange = false;
    }
    // The state later passes expect (a see-through draw left the premultiplied blend).
    glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDisablei(GL_BLEND, 0);
    glDepthMask(GL_TRUE);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    return out;
}

void ForwardPhongPass::uploadLights(const Inputs& in) {
    // std430 arrays may be of any length: the light array grows to the scene.
    const size_t lightCount = in.lights.size();
    if (lightCount > mLightCapacity || !mLightBuffer)
        growBuffer(mLightBuffer, mLightCapacity, std::max<size_t>(lightCount, 8), sizeof(GpuLight),
                   "lights");
    if (lightCount > 0)
        glNamedBufferSubData(mLightBuffer.id(), 0, GLsizeiptr(lightCount * sizeof(GpuLight)),
                             in.lights.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_LIGHTS, mLightBuffer.id());
    if (!in.clusters)
        return;
    // The cluster buffers grow by half again, so a camera that moves does not reallocate every
    // frame.
    const std::vector<uint32_t>& data = in.clusters->data();
    if (data.size() > mClusterCapacity || !mClusterBuffer)
        growBuffer(mClusterBuffer, mClusterCapacity,
                   std::max(data.size() + data.size() / 2, size_t(4096)), sizeof(uint32_t),
                   "light clusters");
    glNamedBufferSubData(mClusterBuffer.id(), 0, GLsizeiptr(data.size() * sizeof(uint32_t)),
                         data.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_LIGHT_CLUSTERS, mClusterBuffer.id());
    const std::vector<glm::vec4>& spheres = in.clusters->spheres();
    if (spheres.size() > mSphereCapacity || !mSphereBuffer)
        growBuffer(mSphereBuffer, mSphereCapacity,
                   std::max(spheres.size() + spheres.size() / 2, size_t(256)), sizeof(glm::vec4),
                   "light spheres");
    if (!spheres.empty())
        glNamedBufferSubData(mSphereBuffer.id(), 0, GLsizeiptr(spheres.size() * sizeof(glm::vec4)),
                             spheres.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_LIGHT_SPHERES, mSphereBuffer.id());
}

void ForwardPhongPass::growBuffer(GlBuffer& buffer, size_t& capacity, size_t elements,
                                  size_t elementBytes, const char* label) {
    capacity = elements;
    buffer = GlBuffer::create();
    buffer.label(label);
    glNamedBufferData(buffer.id(), GLsizeiptr(capacity * elementBytes), nullptr, GL_DYNAMIC_DRAW);
}

void ForwardPhongPass::bindShadowMaps(const ShadowPass::Outputs& shadows) {
    for (size_t i = 0; i < shadows.maps2D.size(); ++i) {
        glBindTextureUnit(GLuint(TEXTURE_SHADOW_2D_FIRST + i), shadows.maps2D[i]);
        glBindSampler(GLuint(TEXTURE_SHADOW_2D_FIRST + i), shadows.sampler);
    }
    for (size_t i = 0; i < shadows.cubes.size(); ++i) {
        glBindTextureUnit(GLuint(TEXTURE_SHADOW_CUBE_FIRST + i), shadows.cubes[i]);
        glBindSampler(GLuint(TEXTURE_SHADOW_CUBE_FIRST + i), shadows.sampler);
    }
    if (shadows.cubeArray) {
        glBindTextureUnit(TEXTURE_SHADOW_CUBE_FIRST, shadows.cubeArray);
        glBindSampler(TEXTURE_SHADOW_CUBE_FIRST, shadows.sampler);
    }
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
}

ForwardPhongPass::FrameState ForwardPhongPass::frameState(const Inputs& in) {
    FrameState frame;
    frame.features = frameVariant(in);
    frame.lightCount = in.lights.size();
    // Lights [0, maps2D) use 2D map i (Renderer orders them so).
    frame.maps2D = std::min<size_t>(in.shadows.maps2D.size(), frame.lightCount);
    for (size_t i = 0; i < frame.maps2D; ++i) {
        const GpuLight& light = in.lights[i];
        mShadowDepth[i] = {light.shadowParams.x, light.shadowParams.z, light.shadowParams.w,
                           light.position.w};
    }
    frame.toRelative = in.frame.toCameraRelative();
    frame.viewProjection = glm::mat4(in.frame.viewProjection() * in.frame.fromCameraRelative());
    frame.previousViewProjection = in.frame.previousViewProjection();
    return frame;
}

ForwardPhongPass::Outputs ForwardPhongPass::clearTargets(const Inputs& in) {
    RenderTargets& targets = in.targets;
    const RenderSettings& settings = in.settings;
    Outputs out;
    out.framebuffer = in.toDisplay ? targets.directFramebuffer.id() : targets.mainFramebuffer.id();
    out.color = in.toDisplay ? targets.display.id() : targets.hdrColor.id();
    out.velocity = in.toDisplay ? 0 : targets.velocity.id();
    out.depth = targets.depth.id();
    out.shadowFactors =
        !in.toDisplay && settings.shadowFactorOutput ? targets.shadowFactors.id() : 0;
    const GLuint framebuffer = out.framebuffer;
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, targets.width(), targets.height());
    if (in.toDisplay) {
        // The background's display value, as the display pass would give it.
        const glm::vec4 clear = DisplayPass::displayValue(settings.clearColor, settings);
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, glm::value_ptr(clear));
    } else {
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, glm::value_ptr(settings.clearColor));
        const float zeroVelocity[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glClearNamedFramebufferfv(framebuffer, GL_COLOR, 1, zeroVelocity);
        if (settings.shadowFactorOutput) {
            const float noGeometry[4] = {-1.0f, -1.0f, -1.0f, -1.0f};
            glClearNamedFramebufferfv(framebuffer, GL_COLOR, 2, noGeometry);
        }
    }
    // Reversed-Z: the far plane (or infinity) is depth 0 and nearer is greater.
    const float farDepth = in.frame.reversedZ ? 0.0f : 1.0f;
    glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &farDepth);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(in.frame.reversedZ ? GL_GREATER : GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    return out;
}

size_t ForwardPhongPass::prepareDraws(const Inputs& in, const PhongVariant& features) {
    // Opaque and mask draws front to back (less overdraw: on llvmpipe a rejected fragment costs
    // far less than a shaded one), then by variant and material; blended ones keep their
    // back-to-front order.
    mPrepared.clear();
    size_t firstBlended = 0; // in mPrepared: the items outside the view are left out
    for (size_t index = 0; index < in.draws.items.size(); ++index) {
        const DrawItem& item = in.draws.items[index];
        if (!item.inView)
            continue;
        firstBlended += index < in.draws.firstBlended ? 1 : 0;
        const PhongVariant variant = variantFor(in.gpuScene, item, features);
        const MaterialId material = item.primitive->material;
        mPrepared.push_back({&item, &variantProgram(variant), variant.key(),
                             material.valid() ? uint32_t(material.index()) : UINT32_MAX,
                             uint32_t(index)});
    }
    const auto opaqueEnd = mPrepared.begin() + std::ptrdiff_t(firstBlended);
    std::sort(mPrepared.begin(), opaqueEnd, [](const PreparedDraw& a, const PreparedDraw& b) {
        if (a.item->viewDepth != b.item->viewDepth)
            return a.item->viewDepth < b.item->viewDepth;
        if (a.variantKey != b.variantKey)
            return a.variantKey < b.variantKey;
        if (a.material != b.material)
            return a.material < b.material;
        return a.order < b.order;
    });
    return firstBlended;
}

void ForwardPhongPass::drawRange(const Inputs& in, const FrameState& frame, size_t begin,
                                 size_t end, BoundState& bound, Outputs& out) {
    for (size_t index = begin; index < end; ++index) {
        const PreparedDraw& draw = mPrepared[index];
        const VariantProgram& vp = *draw.program;
        // Program and material uniforms only when they change (the sort groups them).
        const bool switched = &vp != bound.program;
        if (switched) {
            vp.program->use();
            ++out.programSwitches;
            setFrameUniforms(vp, in, frame);
            bound.program = &vp;
            // See-through (transmission) variants write premultiplied colour.
            if (mBlendedRange)
                glBlendFuncSeparatei(
                    0, draw.variantKey & PhongVariant::Transmission ? GL_ONE : GL_SRC_ALPHA,
                    GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        }
        if (switched || draw.material != bound.material) {
            bound.material = draw.material;
            setMaterialUniforms(vp, in.gpuScene, *draw.item->primitive, frame.features);
        }
        setDrawUniforms(vp, in, frame, *draw.item);
        drawItem(vp, in.gpuScene, *draw.item, out);
    }
}

void ForwardPhongPass::setFrameUniforms(const VariantProgram& vp, const Inputs& in,
                                        const FrameState& frame) const {
    const RenderSettings& settings = in.settings;
    const GLuint id = vp.program->id();
    glProgramUniform3fv(id, vp.sceneAmbient, 1, glm::value_ptr(settings.ambient));
    glProgramUniform1i(id, vp.lightCount, int(frame.lightCount));
    glProgramUniform1i(id, vp.linearSpotRamp, settings.spotFalloff == SpotFalloff::Linear ? 1 : 0);
    glProgramUniform1f(id, vp.poissonRadius, settings.shadows.poissonRadius);
    if (frame.maps2D > 0)
        glProgramUniform4fv(id, vp.shadowDepth, GLsizei(frame.maps2D),
                            glm::value_ptr(mShadowDepth[0]));
    glProgramUniformMatrix4fv(id, vp.viewProjection, 1, GL_FALSE,
                              glm::value_ptr(frame.viewProjection));
    glProgramUniform1f(id, vp.exposure, settings.exposure);
    if (vp.cascadeAtlas >= 0) {
        const CascadeLookup& cascades = in.shadows.cascades;
        glProgramUniform4fv(id, vp.cascadeSplits, 1, glm::value_ptr(cascades.splits));
        glProgramUniform4fv(id, vp.cascadeAtlas, GLsizei(cascades.count),
                            glm::value_ptr(cascades.atlas[0]));
        glProgramUniform4fv(id, vp.cascadeNormalOffsets, 1, glm::value_ptr(cascades.normalOffsets));
        glProgramUniform2fv(id, vp.cascadeDepth, 1, glm::value_ptr(cascades.depth));
        glProgramUniform3fv(id, vp.cascadeViewForward, 1, glm::value_ptr(cascades.viewForward));
        glProgramUniformMatrix3fv(id, vp.cascadeLightRotation, 1, GL_FALSE,
                                  glm::value_ptr(cascades.lightRotation));
    }
    if (in.clusters && vp.clusterGrid >= 0) {
        const LightClusters& clusters = *in.clusters;
        glProgramUniform3i(id, vp.clusterGrid, LightClusters::kTilesX, LightClusters::kTilesY,
                           LightClusters::kSlices);
        glProgramUniform2iv(id, vp.clusterTile, 1, glm::value_ptr(clusters.tileSize()));
        glProgramUniform2fv(id, vp.clusterDepth, 1, glm::value_ptr(clusters.depthScale()));
        glProgramUniform3fv(id, vp.viewForward, 1,
                            glm::value_ptr(glm::vec3(clusters.viewForward())));
        glProgramUniform1i(id, vp.globalLightCount, int(clusters.globalCount()));
    }
}

void ForwardPhongPass::setMaterialUniforms(const VariantProgram& vp, GpuScene& gpuScene,
                                           const GpuPrimitive& primitive,
                                           const PhongVariant& features) {
    const GLuint id = vp.program->id();
    const Material& material = gpuScene.material(primitive.material);
    const PhongMaterial& phong = gpuScene.phongMaterial(primitive.material);
    glProgramUniform4fv(id, vp.ambient, 1, glm::value_ptr(phong.ambient));
    glProgramUniform4fv(id, vp.diffuse, 1, glm::value_ptr(phong.diffuse));
    glProgramUniform4fv(id, vp.specular, 1, glm::value_ptr(phong.specular));
    glProgramUniform4fv(id, vp.emission, 1, glm::value_ptr(phong.emission));
    glProgramUniform1f(id, vp.shininess, phong.shininess);
    glProgramUniform1f(id, vp.alphaCutoff, material.alphaCutoff);
    const PhongVariant variant = variantFor(gpuScene, primitive, features);
    // The base colour or the dielectric F0 varies per pixel: phong.frag makes m_s per pixel.
    const bool specularTextures = variant.has(PhongVariant::SpecularTexture) ||
                                  variant.has(PhongVariant::SpecularColorTexture);
    if (variant.has(PhongVariant::MetallicRoughnessTexture) ||
        variant.has(PhongVariant::BaseColorTexture) || variant.has(PhongVariant::VertexColors) ||
        specularTextures) {
        glProgramUniform1f(id, vp.metallicFactor, material.metallicFactor);
        glProgramUniform1f(id, vp.roughnessFactor, material.roughnessFactor);
        glProgramUniform3fv(id, vp.dielectricSpecular, 1, glm::value_ptr(phong.dielectricSpecular));
        glProgramUniform3fv(id, vp.baseColorFactor, 1, glm::value_ptr(phong.baseColor));
    } else if (variant.has(PhongVariant::SpecularTail)) {
        glProgramUniform1f(id, vp.roughnessFactor, material.roughnessFactor); // (k2, s2)
    }
    if (variant.has(PhongVariant::PointsAndLines)) // their unlit colour
        glProgramUniform3fv(id, vp.baseColorFactor, 1,
                            glm::value_ptr(glm::vec3(material.baseColorFactor)));
    if (specularTextures) {
        glProgramUniform1f(id, vp.iorF0, dielectricF0(material.ior));
        glProgramUniform1f(id, vp.specularFactor, material.specularFactor);
        glProgramUniform3fv(id, vp.specularColorFactor, 1,
                            glm::value_ptr(material.specularColorFactor));
    }
    bindMaterialTextures(vp, gpuScene, material, phong, variant);
    vp.layers.set(id, gpuScene, material, variant, vp.ambient, vp.diffuse, vp.diffuseWeight);
    if (material.doubleSided) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(GL_BACK);
    }
}

void ForwardPhongPass::bindMaterialTextures(const VariantProgram& vp, GpuScene& gpuScene,
                                            const Material& material, const PhongMaterial& phong,
                                            const PhongVariant& variant) {
    const GLuint id = vp.program->id();
    if (variant.has(PhongVariant::BaseColorTexture))
        bindSlot(gpuScene, id, vp.baseTexcoord, vp.baseTransform, material.baseColorTexture,
                 TEXTURE_BASE_COLOR, true);
    if (variant.has(PhongVariant::EmissiveTexture))
        bindSlot(gpuScene, id, vp.emissiveTexcoord, vp.emissiveTransform, material.emissiveTexture,
                 TEXTURE_EMISSIVE, true);
    if (variant.has(PhongVariant::NormalMap)) {
        bindSlot(gpuScene, id, vp.normalTexcoord, vp.normalTransform, material.normalTexture,
                 TEXTURE_NORMAL, false);
        glProgramUniform1f(id, vp.normalScale, material.normalTexture.scale);
    }
    if (variant.has(PhongVariant::SpecularTexture))
        bindSlot(gpuScene, id, vp.specularTexcoord, vp.specularTransform, material.specularTexture,
                 TEXTURE_SPECULAR, false);
    if (variant.has(PhongVariant::SpecularColorTexture))
        bindSlot(gpuScene, id, vp.specularColorTexcoord, vp.specularColorTransform,
                 material.specularColorTexture, TEXTURE_SPECULAR_COLOR, true);
    if (variant.has(PhongVariant::MetallicRoughnessTexture)) {
        bindSlot(gpuScene, id, vp.metallicRoughnessTexcoord, vp.metallicRoughnessTransform,
                 material.metallicRoughnessTexture, TEXTURE_METALLIC_ROUGHNESS, false);
        glProgramUniform1f(id, vp.diffuseWeight, phong.diffuseWeight);
    }
    if (variant.has(PhongVariant::OcclusionTexture)) {
        bindSlot(gpuScene, id, vp.occlusionTexcoord, vp.occlusionTransform,
                 material.occlusionTexture, TEXTURE_OCCLUSION, false);
        glProgramUniform1f(id, vp.occlusionStrength,
                           std::clamp(material.occlusionTexture.scale, 0.0f, 1.0f));
    }
}

void ForwardPhongPass::setDrawUniforms(const VariantProgram& vp, const Inputs& in,
                                       const FrameState& frame, const DrawItem& item) {
    const GLuint id = vp.program->id();
    const glm::mat4 model(frame.toRelative * item.world);
    glProgramUniformMatrix4fv(id, vp.model, 1, GL_FALSE, glm::value_ptr(model));
    const glm::mat3 normals = normalMatrix(item.world);
    glProgramUniformMatrix3fv(id, vp.normalMatrix, 1, GL_FALSE, glm::value_ptr(normals));
    if (in.shutterMotion) {
        // Open and close in one double-precision product each (as previous/current).
        const ShutterMotion& motion = *in.shutterMotion;
        const glm::dmat4& projection = in.frame.projection;
        // A skinned item's open and close poses are in its joint matrices, relative to the
        // anchor it is drawn at.
        const bool skinned = item.skin.valid();
        const glm::mat4 open(projection * glm::inverse(motion.cameraOpen) *
                             (skinned ? item.world : motion.openWorld[item.node.index()]));
        const glm::mat4 close(projection * glm::inverse(motion.cameraClose) *
                              (skinned ? item.world : motion.closeWorld[item.node.index()]));
        glProgramUniformMatrix4fv(id, vp.previousModelViewProjection, 1, GL_FALSE,
                                  glm::value_ptr(open));
        glProgramUniformMatrix4fv(id, vp.closeModelViewProjection, 1, GL_FALSE,
                                  glm::value_ptr(close));
    } else {
        const glm::mat4 previous(frame.previousViewProjection * item.previousWorld);
        glProgramUniformMatrix4fv(id, vp.previousModelViewProjection, 1, GL_FALSE,
                                  glm::value_ptr(previous));
    }
    // A mirroring transform (negative determinant) reverses the winding on screen.
    glFrontFace(glm::determinant(glm::dmat3(item.world)) < 0.0 ? GL_CW : GL_CCW);
}

void ForwardPhongPass::drawItem(const VariantProgram& vp, GpuScene& gpuScene, const DrawItem& item,
                                Outputs& out) {
    ++out.draws;
    if (item.deformed()) {
        DeformationBuffers::bindDraw(vp.program->id(), vp.deformation, item, gpuScene);
        DeformationBuffers::draw(vp.program->id(), vp.deformation, item, true);
        out.instances += std::max<size_t>(item.instanceCount, 1);
        return;
    }
    const GpuPrimitive& primitive = *item.primitive;
    glBindVertexArray(primitive.vertexArray.id());
    if (primitive.indexed)
        glDrawElements(primitive.drawMode, primitive.elementCount, GL_UNSIGNED_INT, nullptr);
    else
        glDrawArrays(primitive.drawMode, 0, primitive.elementCount);
    ++out.instances;
}

} // namespace penumbra
