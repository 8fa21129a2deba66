#pragma once
// The per-frame data of deformed draws (skinned, morphed, instanced; docs/animation.md): every
// skinned item's joint matrices and every morphed item's active target weights, packed into two
// shader storage buffers that both the main pass and the shadow passes read, and the per-draw
// binding of those and of the primitive's and node's own buffers.
//
// Joint matrices are composed in double, jointWorld * inverseBind, made relative to the item's
// anchor (DrawItem::world, a translation near the model) and only then converted to float, so a
// skinned model 1e7 units from the origin deforms as precisely as one at the origin. Per item:
// the current matrices, then the previous frame's (Scene::previousWorldMatrix, so the same
// history rule as nodes: the first frame and a cut give previous == current) or, with the
// shutter velocity, the open time's, then the close time's. Morph weights: per item the targets
// whose weight is nonzero at either time, as (index, now, previous or open, close).
//
// The storage grows to the largest frame and is kept: a steady frame allocates nothing.

#include "render/DrawList.h"
#include "render/core/FrameContext.h"
#include "render/core/ShutterMotion.h"
#include "render/gl/GlHandle.h"

#include <cstdint>
#include <vector>

namespace penumbra {

class DeformationBuffers {
public:
    // Fills the deformation offsets of draws' items and uploads the frame's matrices and weights.
    void update(const Scene& scene, DrawList& draws, const ShutterMotion* shutter);
    // Binds the frame's buffers (once per pass).
    void bindFrame() const;

    // Uniform locations of the deformation uniforms of one program (-1 where unused).
    struct Uniforms {
        GLint jointBase = -1, jointCount = -1, influenceSets = -1;
        GLint morphBase = -1, morphCount = -1, morphVertexCount = -1, morphSlots = -1;
        GLint instanceBase = -1;
        void locate(GLuint program);
    };
    // Sets a draw's deformation uniforms and binds its primitive's and node's buffers.
    static void bindDraw(GLuint program, const Uniforms& uniforms, const DrawItem& item,
                         const GpuScene& gpuScene);
    // The draw call of an item (instanced when it has instances). Mirroring instances are a
    // second run; with `windingPerRun` (passes that cull faces) it is drawn with the front face
    // flipped from the item's (its node's determinant), which is restored after.
    static void draw(GLuint program, const Uniforms& uniforms, const DrawItem& item,
                     bool windingPerRun);

    // The matrices as uploaded (tests read them back against their own).
    const std::vector<glm::mat4>& jointMatrices() const { return mJoints; }

private:
    void upload(GlBuffer& buffer, size_t& capacity, const void* data, size_t bytes,
                const char* label);

    std::vector<glm::mat4> mJoints, mLastJoints;
    std::vector<glm::vec4> mWeights, mLastWeights;
    std::vector<uint32_t> mNodeJointBase, mNodeMorphBase, mNodeMorphCount; // per node, this frame
    GlBuffer mJointBuffer, mWeightBuffer;
    size_t mJointCapacity = 0, mWeightCapacity = 0;
    uint64_t mGeneration = 1;
};

} // namespace penumbra
