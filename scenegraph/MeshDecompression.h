#pragma once
// Internal to the loader: compressed geometry, decoded into plain buffers before anything
// reads an accessor, so the decoded bytes go through AccessorReader's bounds checks and the
// loader's limits like any other.
//   KHR_draco_mesh_compression (libdraco): each compressed primitive's accessors get a new
//     tightly packed bufferView in a new buffer. An accessor two Draco primitives decode to
//     different bytes is copied for the second (AccessorNotes::copyOf), and a quantized
//     POSITION's grid step is noted (AccessorNotes::quantizationStep) for the min/max check.
//   EXT_meshopt_compression / KHR_meshopt_compression (libmeshoptimizer 0.18): each compressed
//     bufferView is pointed at a new buffer with its decoded bytes. Supported: modes
//     ATTRIBUTES, TRIANGLES, INDICES; filters NONE, OCTAHEDRAL, QUATERNION, EXPONENTIAL;
//     vertex codec version 0, index codec versions 0 and 1. Not supported (refused with a
//     message that says so): the COLOR filter and vertex codec version 1, which need
//     meshoptimizer 0.23 or later.

#include "AccessorNotes.h"
#include "GltfLoader.h"

#include <tiny_gltf.h>

namespace penumbra {

void decompressMeshes(tinygltf::Model& model, const LoadLimits& limits, AccessorNotes& notes);

} // namespace penumbra
