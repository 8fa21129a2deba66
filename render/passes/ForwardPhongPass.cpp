#include "render/passes/ForwardPhongPass.h"

#include "render/gl/DebugGroup.h"
#include "render/passes/DisplayPass.h"

#include "render/ShaderConstants.h"
#include "shaders/common/bindings.glsl"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace penumbra {

namespace {

void setSlot(GLuint program, GLint texcoord, GLint transform, const TextureRef& ref) {
    glProgramUniform1i(program, texcoord, int(ref.texCoord));
    glProgramUniformMatrix3fv(program, transform, 1, GL_FALSE,
                              glm::value_ptr(ref.transform.matrix()));
}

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
    frame.shadowCubes = int(in.shadows.cubes.size());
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
    return mPrograms.emplace(key, entry).first->second;
}

ForwardPhongPass::Counts ForwardPhongPass::execute(const Inputs& in) {
    DebugGroup group("Forward Phong Pass");
    RenderTargets& targets = in.targets;
    const RenderSettings& settings = in.settings;
    Counts counts;

    // Light array, grown to the scene (std430 arrays may be of any length).
    const size_t lightCount = in.lights.size();
    if (lightCount > mLightCapacity || !mLightBuffer) {
        mLightCapacity = std::max<size_t>(lightCount, 8);
        mLightBuffer = GlBuffer::create();
        mLightBuffer.label("lights");
        glNamedBufferData(mLightBuffer.id(), GLsizeiptr(mLightCapacity * sizeof(GpuLight)), nullptr,
                          GL_DYNAMIC_DRAW);
    }
    if (lightCount > 0)
        glNamedBufferSubData(mLightBuffer.id(), 0, GLsizeiptr(lightCount * sizeof(GpuLight)),
                             in.lights.data());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_LIGHTS, mLightBuffer.id());
    if (in.clusters) {
        const std::vector<uint32_t>& data = in.clusters->data();
        if (data.size() > mClusterCapacity || !mClusterBuffer) {
            // Grown by half again, so a camera that moves does not reallocate every frame.
            mClusterCapacity = std::max(data.size() + data.size() / 2, size_t(4096));
            mClusterBuffer = GlBuffer::create();
            mClusterBuffer.label("light clusters");
            glNamedBufferData(mClusterBuffer.id(), GLsizeiptr(mClusterCapacity * sizeof(uint32_t)),
                              nullptr, GL_DYNAMIC_DRAW);
        }
        glNamedBufferSubData(mClusterBuffer.id(), 0, GLsizeiptr(data.size() * sizeof(uint32_t)),
                             data.data());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_LIGHT_CLUSTERS, mClusterBuffer.id());
    }

    for (size_t i = 0; i < in.shadows.maps2D.size(); ++i) {
        glBindTextureUnit(GLuint(TEXTURE_SHADOW_2D_FIRST + i), in.shadows.maps2D[i]);
        glBindSampler(GLuint(TEXTURE_SHADOW_2D_FIRST + i), in.shadows.sampler);
    }
    for (size_t i = 0; i < in.shadows.cubes.size(); ++i) {
        glBindTextureUnit(GLuint(TEXTURE_SHADOW_CUBE_FIRST + i), in.shadows.cubes[i]);
        glBindSampler(GLuint(TEXTURE_SHADOW_CUBE_FIRST + i), in.shadows.sampler);
    }
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    // Lights [0, maps2D) use 2D map i (Renderer orders them so).
    const size_t maps2D = std::min<size_t>(in.shadows.maps2D.size(), lightCount);
    for (size_t i = 0; i < maps2D; ++i) {
        const GpuLight& light = in.lights[i];
        mShadowDepth[i] = {light.shadowParams.x, light.shadowParams.z, light.shadowParams.w,
                           light.position.w};
    }

    const GLuint framebuffer =
        in.toDisplay ? targets.directFramebuffer.id() : targets.mainFramebuffer.id();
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

    // Each draw's variant; opaque and mask draws front to back (less overdraw: on llvmpipe a
    // rejected fragment costs far less than a shaded one), then by variant and material (blended
    // ones keep their back-to-front order).
    const PhongVariant frameFeatures = frameVariant(in);
    mPrepared.clear();
    size_t firstBlended = 0; // in mPrepared: the items outside the view are left out
    for (size_t index = 0; index < in.draws.items.size(); ++index) {
        const DrawItem& item = in.draws.items[index];
        if (!item.inView)
            continue;
        firstBlended += index < in.draws.firstBlended ? 1 : 0;
        const PhongVariant variant = variantFor(in.gpuScene, item, frameFeatures);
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

    const glm::dmat4 toRelative = in.frame.toCameraRelative();
    const glm::mat4 viewProjection(in.frame.viewProjection() * in.frame.fromCameraRelative());
    const glm::dmat4 previousViewProjection = in.frame.previousViewProjection();

    if (in.deformation && in.draws.anyDeformed)
        in.deformation->bindFrame();

    const VariantProgram* current = nullptr;
    uint32_t currentMaterial = 0;
    for (size_t index = 0; index < mPrepared.size(); ++index) {
        const PreparedDraw& draw = mPrepared[index];
        const DrawItem& item = *draw.item;
        if (index == firstBlended) {
            // Blended primitives: colour blends over, depth and velocity stay the opaque ones'.
            glEnablei(GL_BLEND, 0);
            glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                 GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); // factors of the opaque
        }
        const VariantProgram& vp = *draw.program;
        const GLuint id = vp.program->id();
        const bool switched = &vp != current;
        if (switched) {
            vp.program->use();
            ++counts.programSwitches;
            glProgramUniform3fv(id, vp.sceneAmbient, 1, glm::value_ptr(settings.ambient));
            glProgramUniform1i(id, vp.lightCount, int(lightCount));
            glProgramUniform1i(id, vp.linearSpotRamp,
                               settings.spotFalloff == SpotFalloff::Linear ? 1 : 0);
            glProgramUniform1f(id, vp.poissonRadius, settings.shadows.poissonRadius);
            if (maps2D > 0)
                glProgramUniform4fv(id, vp.shadowDepth, GLsizei(maps2D),
                                    glm::value_ptr(mShadowDepth[0]));
            glProgramUniformMatrix4fv(id, vp.viewProjection, 1, GL_FALSE,
                                      glm::value_ptr(viewProjection));
            glProgramUniform1f(id, vp.exposure, settings.exposure);
            if (vp.cascadeAtlas >= 0) {
                const CascadeLookup& cascades = in.shadows.cascades;
                glProgramUniform4fv(id, vp.cascadeSplits, 1, glm::value_ptr(cascades.splits));
                glProgramUniform4fv(id, vp.cascadeAtlas, GLsizei(cascades.count),
                                    glm::value_ptr(cascades.atlas[0]));
                glProgramUniform4fv(id, vp.cascadeNormalOffsets, 1,
                                    glm::value_ptr(cascades.normalOffsets));
                glProgramUniform2fv(id, vp.cascadeDepth, 1, glm::value_ptr(cascades.depth));
                glProgramUniform3fv(id, vp.cascadeViewForward, 1,
                                    glm::value_ptr(cascades.viewForward));
                glProgramUniformMatrix3fv(id, vp.cascadeLightRotation, 1, GL_FALSE,
                                          glm::value_ptr(cascades.lightRotation));
            }
            if (in.clusters && vp.clusterGrid >= 0) {
                const LightClusters& clusters = *in.clusters;
                glProgramUniform3i(id, vp.clusterGrid, LightClusters::kTilesX,
                                   LightClusters::kTilesY, LightClusters::kSlices);
                glProgramUniform2iv(id, vp.clusterTile, 1, glm::value_ptr(clusters.tileSize()));
                glProgramUniform2fv(id, vp.clusterDepth, 1, glm::value_ptr(clusters.depthScale()));
                glProgramUniform3fv(id, vp.viewForward, 1,
                                    glm::value_ptr(glm::vec3(clusters.viewForward())));
                glProgramUniform1i(id, vp.globalLightCount, int(clusters.globalCount()));
            }
            current = &vp;
        }

        const GpuPrimitive& primitive = *item.primitive;
        if (switched || draw.material != currentMaterial) {
            currentMaterial = draw.material;
            const Material& material = in.gpuScene.material(primitive.material);
            const PhongMaterial& phong = in.gpuScene.phongMaterial(primitive.material);
            glProgramUniform4fv(id, vp.ambient, 1, glm::value_ptr(phong.ambient));
            glProgramUniform4fv(id, vp.diffuse, 1, glm::value_ptr(phong.diffuse));
            glProgramUniform4fv(id, vp.specular, 1, glm::value_ptr(phong.specular));
            glProgramUniform4fv(id, vp.emission, 1, glm::value_ptr(phong.emission));
            glProgramUniform1f(id, vp.shininess, phong.shininess);
            glProgramUniform1f(id, vp.alphaCutoff, material.alphaCutoff);
            const PhongVariant variant = variantFor(in.gpuScene, primitive, frameFeatures);
            if (variant.has(PhongVariant::BaseColorTexture)) {
                const TextureRef& ref = material.baseColorTexture;
                setSlot(id, vp.baseTexcoord, vp.baseTransform, ref);
                glBindTextureUnit(TEXTURE_BASE_COLOR, slotTexture(in.gpuScene, ref, true));
                glBindSampler(TEXTURE_BASE_COLOR, in.gpuScene.sampler(ref.texture));
            }
            if (variant.has(PhongVariant::EmissiveTexture)) {
                const TextureRef& ref = material.emissiveTexture;
                setSlot(id, vp.emissiveTexcoord, vp.emissiveTransform, ref);
                glBindTextureUnit(TEXTURE_EMISSIVE, slotTexture(in.gpuScene, ref, true));
                glBindSampler(TEXTURE_EMISSIVE, in.gpuScene.sampler(ref.texture));
            }
            if (variant.has(PhongVariant::NormalMap)) {
                const TextureRef& ref = material.normalTexture;
                setSlot(id, vp.normalTexcoord, vp.normalTransform, ref);
                glProgramUniform1f(id, vp.normalScale, ref.scale);
                glBindTextureUnit(TEXTURE_NORMAL, slotTexture(in.gpuScene, ref, false));
                glBindSampler(TEXTURE_NORMAL, in.gpuScene.sampler(ref.texture));
            }
            // The base colour or the dielectric F0 varies per pixel: phong.frag makes m_s per
            // pixel.
            const bool specularTextures = variant.has(PhongVariant::SpecularTexture) ||
                                          variant.has(PhongVariant::SpecularColorTexture);
            if (variant.has(PhongVariant::MetallicRoughnessTexture) ||
                variant.has(PhongVariant::BaseColorTexture) ||
                variant.has(PhongVariant::VertexColors) || specularTextures) {
                glProgramUniform1f(id, vp.metallicFactor, material.metallicFactor);
                glProgramUniform1f(id, vp.roughnessFactor, material.roughnessFactor);
                glProgramUniform3fv(id, vp.dielectricSpecular, 1,
                                    glm::value_ptr(phong.dielectricSpecular));
                glProgramUniform3fv(id, vp.baseColorFactor, 1, glm::value_ptr(phong.baseColor));
            }
            if (specularTextures) {
                glProgramUniform1f(id, vp.iorF0, dielectricF0(material.ior));
                glProgramUniform1f(id, vp.specularFactor, material.specularFactor);
                glProgramUniform3fv(id, vp.specularColorFactor, 1,
                                    glm::value_ptr(material.specularColorFactor));
            }
            if (variant.has(PhongVariant::SpecularTexture)) {
                const TextureRef& ref = material.specularTexture;
                setSlot(id, vp.specularTexcoord, vp.specularTransform, ref);
                glBindTextureUnit(TEXTURE_SPECULAR, slotTexture(in.gpuScene, ref, false));
                glBindSampler(TEXTURE_SPECULAR, in.gpuScene.sampler(ref.texture));
            }
            if (variant.has(PhongVariant::SpecularColorTexture)) {
                const TextureRef& ref = material.specularColorTexture;
                setSlot(id, vp.specularColorTexcoord, vp.specularColorTransform, ref);
                glBindTextureUnit(TEXTURE_SPECULAR_COLOR, slotTexture(in.gpuScene, ref, true));
                glBindSampler(TEXTURE_SPECULAR_COLOR, in.gpuScene.sampler(ref.texture));
            }
            if (variant.has(PhongVariant::MetallicRoughnessTexture)) {
                const TextureRef& ref = material.metallicRoughnessTexture;
                setSlot(id, vp.metallicRoughnessTexcoord, vp.metallicRoughnessTransform, ref);
                glProgramUniform1f(id, vp.diffuseWeight, phong.diffuseWeight);
                glBindTextureUnit(TEXTURE_METALLIC_ROUGHNESS, slotTexture(in.gpuScene, ref, false));
                glBindSampler(TEXTURE_METALLIC_ROUGHNESS, in.gpuScene.sampler(ref.texture));
            }
            if (variant.has(PhongVariant::OcclusionTexture)) {
                const TextureRef& ref = material.occlusionTexture;
                setSlot(id, vp.occlusionTexcoord, vp.occlusionTransform, ref);
                glProgramUniform1f(id, vp.occlusionStrength, std::clamp(ref.scale, 0.0f, 1.0f));
                glBindTextureUnit(TEXTURE_OCCLUSION, slotTexture(in.gpuScene, ref, false));
                glBindSampler(TEXTURE_OCCLUSION, in.gpuScene.sampler(ref.texture));
            }
            if (material.doubleSided) {
                glDisable(GL_CULL_FACE);
            } else {
                glEnable(GL_CULL_FACE);
                glCullFace(GL_BACK);
            }
        }

        const glm::mat4 model(toRelative * item.world);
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
            const glm::mat4 previous(previousViewProjection * item.previousWorld);
            glProgramUniformMatrix4fv(id, vp.previousModelViewProjection, 1, GL_FALSE,
                                      glm::value_ptr(previous));
        }
        // A mirroring transform (negative determinant) reverses the winding on screen.
        glFrontFace(glm::determinant(glm::dmat3(item.world)) < 0.0 ? GL_CW : GL_CCW);

        if (item.deformed()) {
            DeformationBuffers::bindDraw(id, vp.deformation, item, in.gpuScene);
            DeformationBuffers::draw(item);
            ++counts.draws;
            counts.instances += std::max<size_t>(item.instanceCount, 1);
            continue;
        }
        glBindVertexArray(primitive.vertexArray.id());
        if (primitive.indexed)
            glDrawElements(GL_TRIANGLES, primitive.elementCount, GL_UNSIGNED_INT, nullptr);
        else
            glDrawArrays(GL_TRIANGLES, 0, primitive.elementCount);
        ++counts.draws;
        ++counts.instances;
    }

    glDisablei(GL_BLEND, 0);
    glDepthMask(GL_TRUE);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    return counts;
}

} // namespace penumbra
