#include "render/passes/ForwardPhongPass.h"

#include "render/gl/DebugGroup.h"

#include "shaders/common/bindings.glsl"

#include <glm/gtc/type_ptr.hpp>

#include <string>

namespace penumbra {

namespace {

void setSlot(const Program& program, const char* name, const TextureRef& ref, bool enabled) {
    const std::string prefix(name);
    program.set((prefix + ".enabled").c_str(), enabled ? 1 : 0);
    program.set((prefix + ".texcoord").c_str(), int(ref.texCoord));
    program.set((prefix + ".transform").c_str(), ref.transform.matrix());
}

int alphaModeIndex(AlphaMode mode) {
    switch (mode) {
    case AlphaMode::Mask:
        return 1;
    case AlphaMode::Blend:
        return 2;
    case AlphaMode::Opaque:
        break;
    }
    return 0;
}

} // namespace

void ForwardPhongPass::execute(const Inputs& in) {
    DebugGroup group("Forward Phong Pass");
    RenderTargets& targets = in.targets;
    const RenderSettings& settings = in.settings;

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

    const bool shutterVelocity = in.shutterMotion != nullptr;
    const Program& program =
        mShaders.get("phong.vert", "phong.frag",
                     {{"PCF_MODE", std::to_string(int(settings.shadows.pcf))},
                      {"SHADOW_FACTOR_OUTPUT", settings.shadowFactorOutput ? "1" : "0"},
                      {"SHUTTER_VELOCITY", shutterVelocity ? "1" : "0"},
                      {"ADAPTIVE_PCF", settings.shadows.adaptivePcf ? "1" : "0"}});
    program.use();
    program.set("uSceneAmbient", settings.ambient);
    program.set("uLightCount", int(lightCount));
    program.set("uLinearSpotRamp", settings.spotFalloff == SpotFalloff::Linear ? 1 : 0);
    program.set("uPoissonRadius", settings.shadows.poissonRadius);

    for (size_t i = 0; i < in.shadows.maps2D.size(); ++i) {
        glBindTextureUnit(GLuint(TEXTURE_SHADOW_2D_FIRST + i), in.shadows.maps2D[i]);
        glBindSampler(GLuint(TEXTURE_SHADOW_2D_FIRST + i), in.shadows.sampler);
    }
    for (size_t i = 0; i < in.shadows.cubes.size(); ++i) {
        glBindTextureUnit(GLuint(TEXTURE_SHADOW_CUBE_FIRST + i), in.shadows.cubes[i]);
        glBindSampler(GLuint(TEXTURE_SHADOW_CUBE_FIRST + i), in.shadows.sampler);
    }
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);

    glBindFramebuffer(GL_FRAMEBUFFER, targets.mainFramebuffer.id());
    glViewport(0, 0, targets.width(), targets.height());
    glClearNamedFramebufferfv(targets.mainFramebuffer.id(), GL_COLOR, 0,
                              glm::value_ptr(settings.clearColor));
    const float zeroVelocity[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    glClearNamedFramebufferfv(targets.mainFramebuffer.id(), GL_COLOR, 1, zeroVelocity);
    if (settings.shadowFactorOutput) {
        const float noGeometry[4] = {-1.0f, -1.0f, -1.0f, -1.0f};
        glClearNamedFramebufferfv(targets.mainFramebuffer.id(), GL_COLOR, 2, noGeometry);
    }
    const float one = 1.0f;
    glClearNamedFramebufferfv(targets.mainFramebuffer.id(), GL_DEPTH, 0, &one);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);

    const glm::dmat4 toRelative = in.frame.toCameraRelative();
    const glm::mat4 viewProjection(in.frame.viewProjection() * in.frame.fromCameraRelative());
    const glm::dmat4 previousViewProjection = in.frame.previousViewProjection();
    program.set("uViewProjection", viewProjection);

    for (size_t index = 0; index < in.draws.items.size(); ++index) {
        const DrawItem& item = in.draws.items[index];
        if (index == in.draws.firstBlended) {
            // Blended primitives: colour blends over, depth and velocity stay the opaque ones'.
            glEnablei(GL_BLEND, 0);
            glBlendFuncSeparatei(0, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                 GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
            glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
            glColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); // factors of the opaque
        }
        const GpuPrimitive& primitive = *item.primitive;
        const Material& material = in.gpuScene.material(primitive.material);
        const PhongMaterial& phong = in.gpuScene.phongMaterial(primitive.material);

        const glm::mat4 model(toRelative * item.world);
        program.set("uModel", model);
        program.set("uNormalMatrix",
                    glm::mat3(glm::transpose(glm::inverse(glm::dmat3(item.world)))));
        if (shutterVelocity) {
            // Open and close in one double-precision product each (as previous/current).
            const ShutterMotion& motion = *in.shutterMotion;
            const glm::dmat4 projection = in.frame.projection;
            program.set("uPreviousModelViewProjection",
                        glm::mat4(projection * glm::inverse(motion.cameraOpen) *
                                  motion.openWorld[item.node.index()]));
            program.set("uCloseModelViewProjection",
                        glm::mat4(projection * glm::inverse(motion.cameraClose) *
                                  motion.closeWorld[item.node.index()]));
        } else {
            program.set("uPreviousModelViewProjection",
                        glm::mat4(previousViewProjection * item.previousWorld));
        }
        program.set("uHasTangents", primitive.hasTangents ? 1 : 0);
        program.set("uHasColors", primitive.hasColors ? 1 : 0);

        program.set("uMaterialAmbient", phong.ambient);
        program.set("uMaterialDiffuse", phong.diffuse);
        program.set("uMaterialSpecular", phong.specular);
        program.set("uMaterialEmission", phong.emission);
        program.set("uShininess", phong.shininess);
        program.set("uAlphaMode", alphaModeIndex(material.alphaMode));
        program.set("uAlphaCutoff", material.alphaCutoff);
        program.set("uDoubleSided", material.doubleSided ? 1 : 0);
        program.set("uUnlit", material.unlit ? 1 : 0);
        program.set("uNormalScale", material.normalTexture.scale);

        struct Slot {
            const char* name;
            const TextureRef& ref;
            GLuint unit;
            bool srgb;
        };
        const Slot slots[] = {
            {"uBaseColorSlot", material.baseColorTexture, TEXTURE_BASE_COLOR, true},
            {"uEmissiveSlot", material.emissiveTexture, TEXTURE_EMISSIVE, true},
            {"uNormalSlot", material.normalTexture, TEXTURE_NORMAL, false},
        };
        for (const Slot& slot : slots) {
            GLuint texture =
                slot.ref.valid() ? in.gpuScene.texture(slot.ref.texture, slot.srgb) : 0;
            // Normal maps need tangents; without them the interpolated normal is used.
            const bool enabled =
                texture != 0 && (slot.unit != TEXTURE_NORMAL || primitive.hasTangents);
            setSlot(program, slot.name, slot.ref, enabled);
            glBindTextureUnit(slot.unit, texture);
            glBindSampler(slot.unit, enabled ? in.gpuScene.sampler(slot.ref.texture) : 0);
        }

        if (material.doubleSided) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
        // A mirroring transform (negative determinant) reverses the winding on screen.
        glFrontFace(glm::determinant(glm::dmat3(item.world)) < 0.0 ? GL_CW : GL_CCW);

        glBindVertexArray(primitive.vertexArray.id());
        if (primitive.indexed)
            glDrawElements(GL_TRIANGLES, primitive.elementCount, GL_UNSIGNED_INT, nullptr);
        else
            glDrawArrays(GL_TRIANGLES, 0, primitive.elementCount);
    }

    glDisablei(GL_BLEND, 0);
    glDepthMask(GL_TRUE);
    glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
}

} // namespace penumbra
