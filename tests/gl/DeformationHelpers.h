#pragma once
// Shared by the deformation GL tests (docs/animation.md): sample models, an independent CPU
// reference of skinned and morphed vertices in double precision, and phong.vert's outputs read
// back with transform feedback.

#include "render/DeformationBuffers.h"
#include "render/DrawList.h"
#include "render/GpuScene.h"
#include "render/core/FrameContext.h"

#include "scenegraph/Scene.h"

#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace penumbra::test {

// Models/<model>/glTF/<model>.gltf (or glTF-Binary/<model>.glb) of PENUMBRA_SAMPLE_ASSETS;
// REQUIREs that it loads.
Scene loadSample(const std::string& model);

// glTF's formula, straight from the scene's data: the morphed position of vertex v,
// p + sum_t w_t d_t, then skinned sum_i w_i (world(joint_i) * inverseBind_i) or placed by the
// node's world matrix (and `instance`). World coordinates, double precision.
glm::dvec3 referencePosition(const Scene& scene, NodeId node, const Primitive& primitive,
                             size_t vertex, const std::vector<float>& weights,
                             const std::vector<glm::dmat4>& world,
                             const glm::dmat4& instance = glm::dmat4(1.0));

// What phong.vert wrote for each vertex of a draw (per instance, then per vertex).
struct CapturedVertices {
    std::vector<glm::vec3> position; // camera-relative world
    std::vector<glm::vec4> clip, previousClip;
    std::vector<glm::vec4> closeClip; // with a shutter motion only
};
// Runs the draw's phong.vert variant over its vertices as points into a transform feedback
// buffer, with the uniforms ForwardPhongPass sets: velocity from previous/current, or with
// `shutter` (the deformation buffers updated with it) from its open and close times.
CapturedVertices captureVertices(GpuScene& gpuScene, const DeformationBuffers& deformation,
                                 const DrawItem& item, const FrameContext& frame,
                                 const ShutterMotion* shutter = nullptr);

// A still camera at `eye` looking at `target` (previous == current), 64x64, perspective.
FrameContext lookingFrame(const glm::dvec3& eye, const glm::dvec3& target, double yfov = 0.8);

// The draw list and deformation buffers of one frame of `scene`.
struct PreparedFrame {
    DrawList draws;
    DeformationBuffers deformation;
};
void prepareFrame(GpuScene& gpuScene, const FrameContext& frame, PreparedFrame& out,
                  const ShutterMotion* shutter = nullptr);

} // namespace penumbra::test
