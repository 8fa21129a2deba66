// Generated tangents against the ones NormalTangentMirrorTest ships (made by its exporter with
// MikkTSpace): the measurement that chose MikkTSpace over per-vertex accumulation, kept as a
// test so the figures in docs/loading.md cannot drift.

#include "scenegraph/GltfLoader.h"
#include "scenegraph/TangentGenerator.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {

struct Agreement {
    double median = 0, p95 = 0, max = 0; // angle error, degrees, per triangle corner
    double signAgreement = 0;            // fraction of corners with the shipped w
};

Agreement measure(const Primitive& shipped, TangentMethod method) {
    Primitive generated = shipped;
    generated.tangents.clear();
    generateTangents(generated, 0, method);
    REQUIRE(generated.tangents.size() == generated.positions.size());
    REQUIRE(generated.indices.size() == shipped.indices.size());
    std::vector<double> errors;
    size_t sameSign = 0;
    for (size_t i = 0; i < shipped.indices.size(); ++i) {
        const glm::vec4 a = shipped.tangents[shipped.indices[i]];
        const glm::vec4 b = generated.tangents[generated.indices[i]];
        const double cosine = glm::dot(glm::normalize(glm::vec3(a)), glm::normalize(glm::vec3(b)));
        errors.push_back(std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / M_PI);
        sameSign += (a.w < 0) == (b.w < 0);
    }
    std::sort(errors.begin(), errors.end());
    Agreement r;
    r.median = errors[errors.size() / 2];
    r.p95 = errors[errors.size() * 95 / 100];
    r.max = errors.back();
    r.signAgreement = double(sameSign) / double(errors.size());
    return r;
}

} // namespace

TEST_CASE("tangents: MikkTSpace and per-vertex accumulation against NormalTangentMirrorTest") {
    LoadReport report;
    auto scene = loadGltf(fs::path(PENUMBRA_SAMPLE_ASSETS) /
                              "Models/NormalTangentMirrorTest/glTF/NormalTangentMirrorTest.gltf",
                          report);
    REQUIRE_MESSAGE(scene, report.error);
    const Primitive& shipped = scene->meshes[0].primitives[0];
    REQUIRE(!shipped.tangentsGenerated);
    REQUIRE(shipped.tangents.size() == shipped.positions.size());
    const Agreement mikk = measure(shipped, TangentMethod::MikkTSpace);
    const Agreement simple = measure(shipped, TangentMethod::VertexAccumulation);
    // The figures in docs/loading.md. MikkTSpace reproduces the exporter's tangents to
    // rounding; accumulation is off by degrees where triangle sizes and angles vary.
    CHECK(mikk.max < 0.1);
    CHECK(mikk.signAgreement == 1.0);
    CHECK(simple.p95 > 1.0);
    CHECK(simple.max > 5.0);
    CHECK(simple.signAgreement == 1.0);
    MESSAGE("MikkTSpace: median " << mikk.median << " deg, 95% " << mikk.p95 << ", max " << mikk.max
                                  << ", sign agreement " << mikk.signAgreement);
    MESSAGE("accumulation: median " << simple.median << " deg, 95% " << simple.p95 << ", max "
                                    << simple.max << ", sign agreement " << simple.signAgreement);
}

TEST_CASE("tangents: NormalTangentTest gets generated tangents on its normal-mapped primitives") {
    LoadReport report;
    auto scene = loadGltf(fs::path(PENUMBRA_SAMPLE_ASSETS) /
                              "Models/NormalTangentTest/glTF/NormalTangentTest.gltf",
                          report);
    REQUIRE_MESSAGE(scene, report.error);
    size_t generated = 0;
    for (const Mesh& mesh : scene->meshes)
        for (const Primitive& p : mesh.primitives) {
            const bool normalMapped =
                p.material.valid() && scene->materials[p.material.index()].normalTexture.valid();
            CHECK(p.tangentsGenerated == normalMapped);
            if (p.tangentsGenerated) {
                ++generated;
                CHECK(p.tangents.size() == p.positions.size());
                for (const glm::vec4& t : p.tangents)
                    CHECK(std::abs(t.w) == 1.0f);
            }
        }
    CHECK(generated > 0);
}
