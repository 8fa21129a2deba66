#pragma once
// Tangents for normal mapping when a file has none (glTF 2.0, 3.7.2.1: "client
// implementations SHOULD calculate tangents using default MikkTSpace algorithms with the
// specified vertex positions, normals, and texture coordinates associated with the normal
// texture"). Written from the published description of MikkTSpace (M. Mikkelsen, "Simulation
// of Wrinkled Surfaces Revisited", 2008, and the algorithm notes at mikktspace.com):
//   1. Per triangle, the direction in which the texture's u grows, from positions and UVs,
//      normalized and flipped where the UV mapping is mirrored (negative signed UV area,
//      measured with v pointing up as MikkTSpace has it; glTF stores v pointing down).
//   2. Corners are welded by value (position, normal and UV equal), as MikkTSpace does, and a
//      welded vertex gets one tangent space per orientation (mirrored or not) of the
//      triangles around it.
//   3. Each triangle's tangent is projected into the vertex normal's plane and added with the
//      weight of the triangle's corner angle (also measured in that plane); the sum is
//      normalized. w is +1 for unmirrored triangles and -1 for mirrored ones.
// A vertex whose triangles have both orientations (a mirror seam) is split in two. Triangles
// with zero UV area take the tangent space of another triangle at the same vertex.
//
// VertexAccumulation is the simpler classic method (Lengyel 2001: per-vertex sums of the
// unnormalized face tangents and bitangents, Gram-Schmidt, sign from the bitangent); it is
// kept for the measurement in tests/cpu/TangentGeneratorTest.cpp that chose MikkTSpace.

#include "Mesh.h"

namespace penumbra {

enum class TangentMethod { MikkTSpace, VertexAccumulation };

// Fills p.tangents from p.positions, p.normals and p.texcoords[texCoord] of a triangle list
// (indexed or not); may add vertices (split mirror seams), duplicating every per-vertex array
// and the morph targets. Does nothing when normals or that UV set are missing.
void generateTangents(Primitive& p, uint32_t texCoord,
                      TangentMethod method = TangentMethod::MikkTSpace);

} // namespace penumbra
