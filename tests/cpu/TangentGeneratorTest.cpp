// Tangent generation on a hand-computed case: a quad whose UVs are mirrored at its middle, the
// layout of a symmetric character's texture. Left half: u grows with x, so T = +x; right half:
// u shrinks with x, so T = -x, and the bitangent cross(N, T) * w must still point up the
// texture (+y, glTF v decreasing), so w = +1 on the left, -1 on the right. The two vertices on
// the mirror line are shared by both halves and must be split.

#include "scenegraph/TangentGenerator.h"

#include <doctest/doctest.h>

#include <glm/glm.hpp>

using namespace penumbra;

namespace {
//   D(0,1) E(1,1) F(2,1)
//   A(0,0) B(1,0) C(2,0)      u = x on the left, u = 2 - x on the right, v = 1 - y
Primitive mirroredQuad() {
    Primitive p;
    p.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 1, 0}};
    p.normals.assign(6, {0, 0, 1});
    p.texcoords[0] = {{0, 1}, {1, 1}, {0, 1}, {0, 0}, {1, 0}, {0, 0}};
    p.indices = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
    return p;
}
} // namespace

TEST_CASE("tangents: a mirrored quad gets +x / -x and split seam vertices, both methods") {
    for (TangentMethod method : {TangentMethod::MikkTSpace, TangentMethod::VertexAccumulation}) {
        Primitive p = mirroredQuad();
        generateTangents(p, 0, method);
        REQUIRE(p.tangents.size() == p.positions.size());
        if (method == TangentMethod::MikkTSpace) {
            // B and E get a second copy for the right half.
            CHECK(p.positions.size() == 8);
            REQUIRE(p.indices.size() == 12);
            for (size_t i = 0; i < 12; ++i) {
                const glm::vec4 expected = i < 6 ? glm::vec4(1, 0, 0, 1) : glm::vec4(-1, 0, 0, -1);
                CAPTURE(i);
                CHECK(glm::length(p.tangents[p.indices[i]] - expected) < 1e-6f);
            }
            CHECK(p.positions[p.indices[6]] == glm::vec3(1, 0, 0)); // B's copy
            CHECK(p.indices[6] != 1u);
            CHECK(p.texcoords[0].size() == 8);
        } else {
            // Accumulation has one tangent per vertex: the seam vertices average +x and -x
            // to nothing and fall back to an arbitrary perpendicular; the outer ones are right.
            CHECK(p.positions.size() == 6);
            CHECK(glm::length(p.tangents[0] - glm::vec4(1, 0, 0, 1)) < 1e-6f);
            CHECK(glm::length(p.tangents[2] - glm::vec4(-1, 0, 0, -1)) < 1e-6f);
        }
    }
}

TEST_CASE("tangents: nothing is generated without normals or the UV set") {
    Primitive p = mirroredQuad();
    p.normals.clear();
    generateTangents(p, 0);
    CHECK(p.tangents.empty());
    Primitive q = mirroredQuad();
    generateTangents(q, 1);
    CHECK(q.tangents.empty());
}
