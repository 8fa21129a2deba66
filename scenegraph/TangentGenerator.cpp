#include "TangentGenerator.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <map>
#include <unordered_map>

namespace penumbra {
namespace {

// glTF's v axis points down (its UV origin is the image's top-left corner); MikkTSpace's, and
// the w convention of the tangents exporters write, points up. Measured on
// NormalTangentMirrorTest: with v as stored every w comes out inverted, with v up all agree.
glm::vec2 upV(glm::vec2 delta) {
    return {delta.x, -delta.y};
}

struct FaceFrame {
    glm::vec3 tangent{0.0f}; // unit, along +u; (0,0,0) for zero UV area
    bool preservesOrientation = true;
};

// Step 1: the triangle's direction of growing u. With d1, d2 the edges from corner 0 and
// (s1, t1), (s2, t2) their UV deltas, the tangent solving d = T*s + B*t is
// (t2 * d1 - t1 * d2) / (s1 * t2 - s2 * t1).
FaceFrame faceFrame(const glm::vec3 p[3], const glm::vec2 uv[3]) {
    const glm::vec3 d1 = p[1] - p[0], d2 = p[2] - p[0];
    const glm::vec2 t1 = upV(uv[1] - uv[0]), t2 = upV(uv[2] - uv[0]);
    const float area = t1.x * t2.y - t1.y * t2.x;
    FaceFrame f;
    f.preservesOrientation = area > 0.0f;
    const glm::vec3 os = t2.y * d1 - t1.y * d2;
    const float length = glm::length(os);
    if (area != 0.0f && length > 0.0f && std::isfinite(length))
        f.tangent = os * ((f.preservesOrientation ? 1.0f : -1.0f) / length);
    return f;
}

glm::vec3 projected(const glm::vec3& v, const glm::vec3& n) {
    return v - n * glm::dot(n, v);
}

glm::vec3 safeNormalize(const glm::vec3& v) {
    const float length = glm::length(v);
    return length > 0.0f && std::isfinite(length) ? v / length : glm::vec3(0.0f);
}

// Any unit vector perpendicular to n: the fallback for a vertex without UV information.
glm::vec3 anyPerpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 t = safeNormalize(axis - n * glm::dot(n, axis));
    return glm::length(t) > 0.0f ? t : glm::vec3(1, 0, 0);
}

// The corners of the triangle list, as vertex indices.
std::vector<uint32_t> cornerVertices(const Primitive& p) {
    if (!p.indices.empty())
        return p.indices;
    std::vector<uint32_t> corners(p.positions.size() - p.positions.size() % 3);
    for (size_t i = 0; i < corners.size(); ++i)
        corners[i] = uint32_t(i);
    return corners;
}

// Step 2's welding: one id per distinct (position, normal, uv) value.
std::vector<uint32_t> weldByValue(const Primitive& p, const std::vector<glm::vec2>& uvs) {
    struct Key {
        float v[8];
        bool operator==(const Key& o) const { return std::memcmp(v, o.v, sizeof v) == 0; }
    };
    struct Hash {
        size_t operator()(const Key& k) const {
            size_t h = 1469598103934665603ull;
            const auto* b = reinterpret_cast<const unsigned char*>(k.v);
            for (size_t i = 0; i < sizeof k.v; ++i)
                h = (h ^ b[i]) * 1099511628211ull;
            return h;
        }
    };
    std::unordered_map<Key, uint32_t, Hash> ids;
    std::vector<uint32_t> weld(p.positions.size());
    for (size_t v = 0; v < p.positions.size(); ++v) {
        Key k{{p.positions[v].x, p.positions[v].y, p.positions[v].z, p.normals[v].x, p.normals[v].y,
               p.normals[v].z, uvs[v].x, uvs[v].y}};
        for (float& f : k.v)
            f = f == 0.0f ? 0.0f : f; // -0 welds with +0
        weld[v] = ids.try_emplace(k, uint32_t(ids.size())).first->second;
    }
    return weld;
}

std::vector<glm::vec4> mikkCornerTangents(const Primitive& p, const std::vector<glm::vec2>& uvs,
                                          const std::vector<uint32_t>& corners) {
    const std::vector<uint32_t> weld = weldByValue(p, uvs);
    // Step 3's sums, per (welded vertex, orientation).
    std::vector<glm::vec3> sums(size_t(2) * p.positions.size(), glm::vec3(0.0f));
    std::vector<FaceFrame> faces(corners.size() / 3);
    for (size_t f = 0; f < faces.size(); ++f) {
        glm::vec3 pos[3];
        glm::vec2 uv[3];
        for (int c = 0; c < 3; ++c) {
            pos[c] = p.positions[corners[f * 3 + size_t(c)]];
            uv[c] = uvs[corners[f * 3 + size_t(c)]];
        }
        faces[f] = faceFrame(pos, uv);
        if (faces[f].tangent == glm::vec3(0.0f))
            continue;
        for (int c = 0; c < 3; ++c) {
            const uint32_t v = corners[f * 3 + size_t(c)];
            const glm::vec3 n = safeNormalize(p.normals[v]);
            // The corner angle between its two edges, in the normal's plane.
            const glm::vec3 e1 = safeNormalize(projected(pos[(c + 1) % 3] - pos[c], n));
            const glm::vec3 e2 = safeNormalize(projected(pos[(c + 2) % 3] - pos[c], n));
            const float angle = std::acos(std::clamp(glm::dot(e1, e2), -1.0f, 1.0f));
            const glm::vec3 t = safeNormalize(projected(faces[f].tangent, n));
            sums[size_t(weld[v]) * 2 + (faces[f].preservesOrientation ? 0 : 1)] += angle * t;
        }
    }
    std::vector<glm::vec4> out(corners.size());
    for (size_t i = 0; i < corners.size(); ++i) {
        const uint32_t v = corners[i];
        const FaceFrame& face = faces[i / 3];
        const size_t base = size_t(weld[v]) * 2;
        // A zero-UV-area triangle takes a space of its vertex, the unmirrored one first.
        size_t slot = face.preservesOrientation ? 0 : 1;
        if (face.tangent == glm::vec3(0.0f))
            slot = glm::length(sums[base]) > 0.0f ? 0 : 1;
        glm::vec3 t = safeNormalize(sums[base + slot]);
        if (t == glm::vec3(0.0f))
            t = anyPerpendicular(safeNormalize(p.normals[v]));
        out[i] = glm::vec4(t, slot == 0 ? 1.0f : -1.0f);
    }
    return out;
}

std::vector<glm::vec4> accumulatedCornerTangents(const Primitive& p,
                                                 const std::vector<glm::vec2>& uvs,
                                                 const std::vector<uint32_t>& corners) {
    std::vector<glm::vec3> tan(p.positions.size(), glm::vec3(0.0f));
    std::vector<glm::vec3> bit(p.positions.size(), glm::vec3(0.0f));
    for (size_t f = 0; f + 2 < corners.size(); f += 3) {
        const uint32_t i0 = corners[f], i1 = corners[f + 1], i2 = corners[f + 2];
        const glm::vec3 d1 = p.positions[i1] - p.positions[i0];
        const glm::vec3 d2 = p.positions[i2] - p.positions[i0];
        const glm::vec2 t1 = upV(uvs[i1] - uvs[i0]), t2 = upV(uvs[i2] - uvs[i0]);
        const float area = t1.x * t2.y - t1.y * t2.x;
        if (area == 0.0f)
            continue;
        const glm::vec3 s = (t2.y * d1 - t1.y * d2) / area;
        const glm::vec3 t = (t1.x * d2 - t2.x * d1) / area;
        for (uint32_t v : {i0, i1, i2})
            tan[v] += s, bit[v] += t;
    }
    std::vector<glm::vec4> out(corners.size());
    for (size_t i = 0; i < corners.size(); ++i) {
        const uint32_t v = corners[i];
        const glm::vec3 n = safeNormalize(p.normals[v]);
        glm::vec3 t = safeNormalize(projected(tan[v], n));
        if (t == glm::vec3(0.0f))
            t = anyPerpendicular(n);
        out[i] = glm::vec4(t, glm::dot(glm::cross(n, t), bit[v]) < 0.0f ? -1.0f : 1.0f);
    }
    return out;
}

// Gives each corner its tangent: a vertex keeps its place with the first tangent a corner
// gives it, and a copy of it is appended for each further tangent (a mirror seam).
void assignCornerTangents(Primitive& p, const std::vector<uint32_t>& corners,
                          const std::vector<glm::vec4>& tangents) {
    const size_t n = p.positions.size();
    if (p.indices.empty() && corners.size() == n) { // one corner per vertex: nothing splits
        p.tangents = tangents;
        return;
    }
    std::vector<glm::vec4> vertexTangents(n);
    std::vector<bool> assigned(n, false);
    std::vector<uint32_t> sourceOf; // appended copy k -> original vertex
    std::map<std::pair<uint32_t, std::array<float, 4>>, uint32_t> copies;
    std::vector<uint32_t> indices(corners.size());
    for (size_t i = 0; i < corners.size(); ++i) {
        const uint32_t v = corners[i];
        const glm::vec4& t = tangents[i];
        if (!assigned[v]) {
            assigned[v] = true;
            vertexTangents[v] = t;
        }
        if (vertexTangents[v] == t) {
            indices[i] = v;
            continue;
        }
        const auto [it, added] = copies.try_emplace(std::pair{v, std::array{t.x, t.y, t.z, t.w}},
                                                    uint32_t(n + sourceOf.size()));
        if (added) {
            sourceOf.push_back(v);
            vertexTangents.push_back(t);
        }
        indices[i] = it->second;
    }
    for (size_t v = 0; v < n; ++v) // vertices no triangle uses
        if (!assigned[v])
            vertexTangents[v] = glm::vec4(anyPerpendicular(safeNormalize(p.normals[v])), 1.0f);
    auto append = [&](auto& values) {
        if (values.size() != n)
            return;
        values.reserve(n + sourceOf.size());
        for (uint32_t s : sourceOf)
            values.push_back(values[s]);
    };
    append(p.positions);
    append(p.normals);
    append(p.texcoords[0]);
    append(p.texcoords[1]);
    append(p.colors);
    for (auto& target : p.targets) {
        append(target.positions);
        append(target.normals);
        append(target.tangents);
    }
    // Skin influences: influenceSets entries per vertex (Mesh.h).
    const size_t sets = p.influenceSets;
    if (sets > 0 && p.influences.size() == n * sets) {
        p.influences.reserve((n + sourceOf.size()) * sets);
        for (uint32_t s : sourceOf)
            for (size_t k = 0; k < sets; ++k)
                p.influences.push_back(p.influences[size_t(s) * sets + k]);
    }
    p.tangents = std::move(vertexTangents);
    if (!p.indices.empty() || !sourceOf.empty())
        p.indices = std::move(indices);
}

} // namespace

void generateTangents(Primitive& p, uint32_t texCoord, TangentMethod method) {
    if (texCoord > 1 || p.mode != PrimitiveMode::Triangles)
        return;
    const std::vector<glm::vec2>& uvs = p.texcoords[texCoord];
    if (p.normals.size() != p.positions.size() || uvs.size() != p.positions.size() ||
        p.positions.empty())
        return;
    const std::vector<uint32_t> corners = cornerVertices(p);
    if (corners.empty())
        return;
    const std::vector<glm::vec4> tangents = method == TangentMethod::MikkTSpace
                                                ? mikkCornerTangents(p, uvs, corners)
                                                : accumulatedCornerTangents(p, uvs, corners);
    assignCornerTangents(p, corners, tangents);
}

} // namespace penumbra
