#include "render/DeformationBuffers.h"

#include "shaders/common/bindings.glsl"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

namespace penumbra {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

// Target t's weight, 0 beyond the weights given (glTF: missing weights are 0).
float weightAt(const std::vector<float>& weights, size_t t) {
    return t < weights.size() ? weights[t] : 0.0f;
}

} // namespace

void DeformationBuffers::update(const Scene& scene, DrawList& draws, const ShutterMotion* shutter) {
    mJoints.clear();
    mWeights.clear();
    if (!draws.anyDeformed)
        return;
    mNodeJointBase.assign(scene.nodeCount(), kNone);
    mNodeMorphBase.assign(scene.nodeCount(), kNone);
    mNodeMorphCount.assign(scene.nodeCount(), 0);
    const std::vector<glm::dmat4>& world = scene.worldMatrices();
    const std::vector<glm::dmat4>& previous =
        shutter ? shutter->openWorld : scene.previousWorldMatrices();
    for (DrawItem& item : draws.items) {
        const size_t node = item.node.index();
        if (item.skin.valid()) {
            const Skin& skin = scene.skins[item.skin.index()];
            if (mNodeJointBase[node] == kNone) {
                // Anchor-relative, composed in double before the float conversion.
                const glm::dmat4 toAnchor = glm::inverse(item.world);
                mNodeJointBase[node] = uint32_t(mJoints.size());
                auto append = [&](const std::vector<glm::dmat4>& matrices) {
                    for (size_t j = 0; j < skin.joints.size(); ++j)
                        mJoints.emplace_back(toAnchor * matrices[skin.joints[j].index()] *
                                             skin.inverseBindMatrices[j]);
                };
                append(world);
                append(previous);
                if (shutter)
                    append(shutter->closeWorld);
            }
            item.jointBase = mNodeJointBase[node];
            item.jointCount = uint32_t(skin.joints.size());
        }
        if (item.morphed) {
            if (mNodeMorphBase[node] == kNone) {
                const Node& n = scene.node(item.node);
                const std::vector<float>& now = n.weights;
                const std::vector<float>& before = shutter && node < shutter->openWeights.size()
                                                       ? shutter->openWeights[node]
                                                       : scene.previousWeights(item.node);
                const std::vector<float>* close = shutter && node < shutter->closeWeights.size()
                                                      ? &shutter->closeWeights[node]
                                                      : nullptr;
                mNodeMorphBase[node] = uint32_t(mWeights.size());
                const size_t targets = item.primitive->morphTargets;
                for (size_t t = 0; t < targets; ++t) {
                    const float w0 = weightAt(now, t), w1 = weightAt(before, t);
                    const float w2 = close ? weightAt(*close, t) : w0;
                    if (w0 != 0.0f || w1 != 0.0f || w2 != 0.0f) // only targets that move it
                        mWeights.emplace_back(float(t), w0, w1, w2);
                }
                mNodeMorphCount[node] = uint32_t(mWeights.size()) - mNodeMorphBase[node];
            }
            item.morphBase = mNodeMorphBase[node];
            item.morphCount = mNodeMorphCount[node];
        }
    }
    // Every deformed item gets the frame's pose generation: a changed pose re-renders the shadow
    // maps (ShadowPass compares it with the casters it last drew), a still one reuses them.
    if (mJoints != mLastJoints || mWeights != mLastWeights)
        ++mGeneration;
    mLastJoints = mJoints;
    mLastWeights = mWeights;
    for (DrawItem& item : draws.items)
        item.deformation = item.deformed() ? mGeneration : 0;
    upload(mJointBuffer, mJointCapacity, mJoints.data(), mJoints.size() * sizeof(glm::mat4),
           "joint-matrices");
    upload(mWeightBuffer, mWeightCapacity, mWeights.data(), mWeights.size() * sizeof(glm::vec4),
           "morph-weights");
}

void DeformationBuffers::upload(GlBuffer& buffer, size_t& capacity, const void* data, size_t bytes,
                                const char* label) {
    if (bytes == 0)
        return;
    if (bytes > capacity || !buffer) {
        capacity = std::max<size_t>(bytes * 2, 1024);
        buffer = GlBuffer::create();
        buffer.label(label);
        glNamedBufferData(buffer.id(), GLsizeiptr(capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    glNamedBufferSubData(buffer.id(), 0, GLsizeiptr(bytes), data);
}

void DeformationBuffers::bindFrame() const {
    if (mJointBuffer)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_JOINTS, mJointBuffer.id());
    if (mWeightBuffer)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_MORPH_WEIGHTS, mWeightBuffer.id());
}

void DeformationBuffers::Uniforms::locate(GLuint program) {
    jointBase = glGetUniformLocation(program, "uJointBase");
    jointCount = glGetUniformLocation(program, "uJointCount");
    influenceSets = glGetUniformLocation(program, "uInfluenceSets");
    morphBase = glGetUniformLocation(program, "uMorphBase");
    morphCount = glGetUniformLocation(program, "uMorphCount");
    morphVertexCount = glGetUniformLocation(program, "uMorphVertexCount");
    morphSlots = glGetUniformLocation(program, "uMorphSlots");
    instanceBase = glGetUniformLocation(program, "uInstanceBase");
}

void DeformationBuffers::bindDraw(GLuint program, const Uniforms& uniforms, const DrawItem& item,
                                  const GpuScene& gpuScene) {
    const GpuPrimitive& primitive = *item.primitive;
    if (item.skin.valid()) {
        glProgramUniform1i(program, uniforms.jointBase, int(item.jointBase));
        glProgramUniform1i(program, uniforms.jointCount, int(item.jointCount));
        glProgramUniform1i(program, uniforms.influenceSets, int(primitive.influenceSets));
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_SKIN_INFLUENCES,
                         primitive.influences.id());
    }
    if (item.morphed) {
        glProgramUniform1i(program, uniforms.morphBase, int(item.morphBase));
        glProgramUniform1i(program, uniforms.morphCount, int(item.morphCount));
        glProgramUniform1i(program, uniforms.morphVertexCount, int(primitive.vertexCount));
        glProgramUniform3i(program, uniforms.morphSlots, int(primitive.morphSlots),
                           primitive.morphNormalSlot, primitive.morphTangentSlot);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_MORPH_TARGETS,
                         primitive.morphDisplacements.id());
    }
    if (item.instanceCount > 0)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BUFFER_INSTANCES,
                         gpuScene.instanceBuffer(item.node));
}

void DeformationBuffers::draw(GLuint program, const Uniforms& uniforms, const DrawItem& item,
                              bool windingPerRun) {
    const GpuPrimitive& primitive = *item.primitive;
    glBindVertexArray(primitive.vertexArray.id());
    auto run = [&](uint32_t base, uint32_t count) {
        if (item.instanceCount > 0)
            glProgramUniform1i(program, uniforms.instanceBase, GLint(base));
        if (primitive.indexed)
            glDrawElementsInstanced(primitive.drawMode, primitive.elementCount, GL_UNSIGNED_INT,
                                    nullptr, GLsizei(count));
        else
            glDrawArraysInstanced(primitive.drawMode, 0, primitive.elementCount, GLsizei(count));
    };
    const uint32_t mirrored = std::min(item.mirroredInstances, item.instanceCount);
    const uint32_t kept = std::max<uint32_t>(item.instanceCount, 1) - mirrored;
    if (kept > 0)
        run(0, kept);
    if (mirrored == 0)
        return;
    // The item's own winding follows its node's determinant (ForwardPhongPass::setDrawUniforms).
    const bool nodeMirrors = glm::determinant(glm::dmat3(item.world)) < 0.0;
    if (windingPerRun)
        glFrontFace(nodeMirrors ? GL_CCW : GL_CW);
    run(kept, mirrored);
    if (windingPerRun)
        glFrontFace(nodeMirrors ? GL_CW : GL_CCW);
}

} // namespace penumbra
