// Shader variants of the main pass: each variant declares and reads only what its features
// need (checked against the driver's list of active uniforms), and a draw gets the variant of
// its material, primitive and frame.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "render/GpuScene.h"
#include "render/gl/ShaderLibrary.h"
#include "render/passes/ForwardPhongPass.h"
#include "render/passes/PhongVariant.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <string>

using namespace penumbra;
using namespace penumbra::test;

namespace {

bool isSampler(GLenum type) {
    switch (type) {
    case GL_SAMPLER_2D:
    case GL_SAMPLER_2D_SHADOW:
    case GL_SAMPLER_CUBE:
    case GL_SAMPLER_CUBE_SHADOW:
    case GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW:
        return true;
    default:
        return false;
    }
}

std::string names(const std::vector<ActiveUniform>& uniforms) {
    std::string text;
    for (const auto& uniform : uniforms)
        text += uniform.name + " ";
    return text;
}

const ActiveUniform* find(const std::vector<ActiveUniform>& uniforms, const std::string& name) {
    auto it = std::find_if(uniforms.begin(), uniforms.end(),
                           [&](const ActiveUniform& u) { return u.name == name; });
    return it == uniforms.end() ? nullptr : &*it;
}

size_t samplerCount(const std::vector<ActiveUniform>& uniforms) {
    return size_t(std::count_if(uniforms.begin(), uniforms.end(),
                                [](const ActiveUniform& u) { return isSampler(u.type); }));
}

std::vector<ActiveUniform> uniformsOf(ShaderLibrary& library, const PhongVariant& variant) {
    return library.get("phong.vert", "phong.frag", variant.defines()).activeUniforms();
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("phong variant: an untextured material lit by an unshadowed light reads no sampler") {
        requireGlContext();
        ShaderLibrary library;
        PhongVariant variant;
        variant.flags = PhongVariant::DirectionalLights;
        const auto uniforms = uniformsOf(library, variant);
        INFO(names(uniforms));
        CHECK(samplerCount(uniforms) == 0);
        CHECK(find(uniforms, "uBaseColorSlot.transform") == nullptr);
        CHECK(find(uniforms, "uAlphaCutoff") == nullptr);
        CHECK(find(uniforms, "uLinearSpotRamp") == nullptr);
        CHECK(find(uniforms, "uPoissonRadius") == nullptr);
        // What it does read: the model matrices, the material and the light count.
        CHECK(find(uniforms, "uModel") != nullptr);
        CHECK(find(uniforms, "uMaterialDiffuse") != nullptr);
        CHECK(find(uniforms, "uLightCount") != nullptr);
    }

    TEST_CASE("phong variant: clustered light lists add their uniforms, unlit drops them") {
        requireGlContext();
        ShaderLibrary library;
        PhongVariant plain;
        plain.flags = PhongVariant::DirectionalLights | PhongVariant::PointLights;
        PhongVariant clustered = plain;
        clustered.flags |= PhongVariant::ClusteredLights;
        const char* clusterUniforms[] = {"uClusterGrid", "uClusterTile", "uClusterDepth",
                                         "uViewForward", "uGlobalLightCount"};
        const auto plainUniforms = uniformsOf(library, plain);
        const auto clusteredUniforms = uniformsOf(library, clustered);
        INFO(names(clusteredUniforms));
        for (const char* name : clusterUniforms) {
            CAPTURE(name);
            CHECK(find(plainUniforms, name) == nullptr);
            CHECK(find(clusteredUniforms, name) != nullptr);
        }
        CHECK(plain.key() != clustered.key());
        // An unlit material reads no light, clustered or not: the same variant.
        clustered.flags |= PhongVariant::Unlit;
        plain.flags |= PhongVariant::Unlit;
        CHECK(clustered.normalized().key() == plain.normalized().key());
    }

    TEST_CASE("phong variant: two specular lobes add the roughness uniform, unlit drops them") {
        requireGlContext();
        ShaderLibrary library;
        PhongVariant one;
        one.flags = PhongVariant::DirectionalLights;
        PhongVariant two = one;
        two.flags |= PhongVariant::SpecularTail;
        const auto oneUniforms = uniformsOf(library, one);
        const auto twoUniforms = uniformsOf(library, two);
        INFO(names(twoUniforms));
        // The tail lobe's (k2, s2) follow the material's roughness; one lobe reads none.
        CHECK(find(oneUniforms, "uRoughnessFactor") == nullptr);
        CHECK(find(twoUniforms, "uRoughnessFactor") != nullptr);
        CHECK(oneUniforms.size() + 1 == twoUniforms.size());
        CHECK(one.key() != two.key());
        bool defined = false;
        for (const ShaderDefine& define : two.defines())
            defined = defined || define.name == "SPECULAR_TAIL";
        CHECK(defined);
        // An unlit material reads no light: the same variant with one lobe or two.
        one.flags |= PhongVariant::Unlit;
        two.flags |= PhongVariant::Unlit;
        CHECK(one.normalized().key() == two.normalized().key());
    }

    TEST_CASE("phong variant: textures, mask and spot lights add exactly their uniforms") {
        requireGlContext();
        ShaderLibrary library;
        PhongVariant variant;
        variant.flags =
            PhongVariant::BaseColorTexture | PhongVariant::AlphaMask | PhongVariant::SpotLights;
        const auto uniforms = uniformsOf(library, variant);
        INFO(names(uniforms));
        CHECK(samplerCount(uniforms) == 1);
        const ActiveUniform* base = find(uniforms, "uBaseColorTexture");
        REQUIRE(base != nullptr);
        CHECK(base->type == GL_SAMPLER_2D);
        CHECK(find(uniforms, "uBaseColorSlot.transform") != nullptr);
        CHECK(find(uniforms, "uAlphaCutoff") != nullptr);
        CHECK(find(uniforms, "uLinearSpotRamp") != nullptr);
        CHECK(find(uniforms, "uEmissiveTexture") == nullptr);
        CHECK(find(uniforms, "uNormalTexture") == nullptr);

        PhongVariant mapped;
        mapped.flags = PhongVariant::NormalMap | PhongVariant::EmissiveTexture |
                       PhongVariant::DirectionalLights;
        const auto mappedUniforms = uniformsOf(library, mapped);
        INFO(names(mappedUniforms));
        CHECK(samplerCount(mappedUniforms) == 2);
        CHECK(find(mappedUniforms, "uNormalTexture") != nullptr);
        CHECK(find(mappedUniforms, "uNormalScale") != nullptr);
        CHECK(find(mappedUniforms, "uEmissiveTexture") != nullptr);
        CHECK(find(mappedUniforms, "uBaseColorTexture") == nullptr);
    }

    TEST_CASE("phong variant: the shadow sampler arrays hold exactly the frame's maps") {
        requireGlContext();
        ShaderLibrary library;
        PhongVariant variant;
        variant.flags = PhongVariant::DirectionalLights | PhongVariant::PointLights;
        variant.shadowMaps2D = 2;
        variant.shadowCubes = 1;
        variant.pcf = PcfMode::Poisson;
        const auto uniforms = uniformsOf(library, variant);
        INFO(names(uniforms));
        const ActiveUniform* maps = find(uniforms, "uShadowMaps[0]");
        REQUIRE(maps != nullptr);
        CHECK(maps->type == GL_SAMPLER_2D_SHADOW);
        CHECK(maps->size == 2);
        const ActiveUniform* cubes = find(uniforms, "uShadowCubes[0]");
        REQUIRE(cubes != nullptr);
        CHECK(cubes->type == GL_SAMPLER_CUBE_SHADOW);
        CHECK(cubes->size == 1);
        CHECK(samplerCount(uniforms) == 2);
        CHECK(find(uniforms, "uPoissonRadius") != nullptr);

        // More than four cubes: one cube-map array sampler instead of the cube sampler array.
        variant.flags |= PhongVariant::ShadowCubeArray;
        variant.shadowCubes = 6;
        const auto array = uniformsOf(library, variant);
        INFO(names(array));
        const ActiveUniform* cubeArray = find(array, "uShadowCubeArray");
        REQUIRE(cubeArray != nullptr);
        CHECK(cubeArray->type == GL_SAMPLER_CUBE_MAP_ARRAY_SHADOW);
        CHECK(cubeArray->size == 1);
        CHECK(find(array, "uShadowCubes[0]") == nullptr);
        CHECK(samplerCount(array) == 2);
        variant.flags &= ~uint32_t(PhongVariant::ShadowCubeArray);

        // Grid PCF reads no Poisson radius; no cube maps, no cube samplers.
        variant.shadowCubes = 0;
        variant.pcf = PcfMode::Grid16;
        const auto grid = uniformsOf(library, variant);
        INFO(names(grid));
        CHECK(find(grid, "uShadowCubes[0]") == nullptr);
        CHECK(find(grid, "uPoissonRadius") == nullptr);
        CHECK(find(grid, "uShadowMaps[0]") != nullptr);
    }

    TEST_CASE("phong variant: an unlit material drops the frame's lights and shadows") {
        requireGlContext();
        PhongVariant variant;
        variant.flags = PhongVariant::Unlit | PhongVariant::SpotLights | PhongVariant::VertexColors;
        variant.shadowMaps2D = 3;
        const PhongVariant unlit = variant.normalized();
        CHECK(unlit.flags == (PhongVariant::Unlit | PhongVariant::VertexColors));
        CHECK(unlit.shadowMaps2D == 0);
        ShaderLibrary library;
        const auto uniforms = uniformsOf(library, unlit);
        INFO(names(uniforms));
        CHECK(samplerCount(uniforms) == 0);
        CHECK(find(uniforms, "uLightCount") == nullptr);
        CHECK(find(uniforms, "uMaterialEmission") != nullptr);
    }

    TEST_CASE("phong variant: the display output writes one colour, no velocity, and reads the "
              "exposure") {
        requireGlContext();
        ShaderLibrary library;
        PhongVariant hdr;
        hdr.flags = PhongVariant::DirectionalLights;
        PhongVariant display = hdr;
        display.flags |= PhongVariant::DisplayOutput;
        PhongVariant aces = display;
        aces.toneMapping = ToneMapping::Aces;
        CHECK(hdr.key() != display.key());
        CHECK(display.key() != aces.key());
        auto outputs = [&](const PhongVariant& variant) {
            GLint count = 0;
            glGetProgramInterfaceiv(library.get("phong.vert", "phong.frag", variant.defines()).id(),
                                    GL_PROGRAM_OUTPUT, GL_ACTIVE_RESOURCES, &count);
            return count;
        };
        CHECK(outputs(hdr) == 2); // colour and velocity
        CHECK(outputs(display) == 1);
        CHECK(outputs(aces) == 1);
        CHECK(find(uniformsOf(library, hdr), "uExposure") == nullptr);
        CHECK(find(uniformsOf(library, display), "uExposure") != nullptr);
        CHECK(find(uniformsOf(library, aces), "uExposure") != nullptr);
    }

    TEST_CASE("phong variant: a constant light count replaces the uniform count") {
        requireGlContext();
        ShaderLibrary library;
        PhongVariant uniformCount;
        uniformCount.flags = PhongVariant::DirectionalLights | PhongVariant::PointLights;
        PhongVariant twoLights = uniformCount;
        twoLights.constantLights = 2;
        PhongVariant threeLights = uniformCount;
        threeLights.constantLights = 3;
        CHECK(uniformCount.key() != twoLights.key());
        CHECK(twoLights.key() != threeLights.key());
        CHECK(find(uniformsOf(library, uniformCount), "uLightCount") != nullptr);
        CHECK(find(uniformsOf(library, twoLights), "uLightCount") == nullptr);
        CHECK(find(uniformsOf(library, threeLights), "uLightCount") == nullptr);
        // An unlit variant reads no light, so no count either.
        PhongVariant unlit = twoLights;
        unlit.flags |= PhongVariant::Unlit;
        CHECK(unlit.normalized().constantLights == 0);
    }

    TEST_CASE("phong variant: a draw gets the flags of its material and primitive") {
        requireGlContext();
        SceneBuilder builder;
        Material mask = matteMaterial(glm::vec3(0.5f));
        mask.alphaMode = AlphaMode::Mask;
        mask.doubleSided = true;
        Primitive colored = makeBox(glm::vec3(0.5f));
        colored.colors.assign(colored.positions.size(), glm::vec4(1.0f, 0.0f, 0.0f, 1.0f));
        builder.addMesh(colored, builder.addMaterial(mask), glm::dvec3(0.0));
        builder.addMesh(makePlane(2.0f), builder.addMaterial(matteMaterial(glm::vec3(1.0f))),
                        glm::dvec3(0.0));
        Scene scene = builder.finish();
        GpuScene gpuScene(scene);
        PhongVariant frame;
        frame.flags = PhongVariant::PointLights;
        frame.shadowCubes = 1;

        const auto& boxNode = scene.node(scene.meshNodes()[0]);
        const auto& planeNode = scene.node(scene.meshNodes()[1]);
        const PhongVariant box = ForwardPhongPass::variantFor(
            gpuScene, gpuScene.mesh(boxNode.mesh).primitives[0], frame);
        CHECK(box.flags == (PhongVariant::PointLights | PhongVariant::VertexColors |
                            PhongVariant::AlphaMask | PhongVariant::DoubleSided));
        CHECK(box.shadowCubes == 1);
        const PhongVariant plane = ForwardPhongPass::variantFor(
            gpuScene, gpuScene.mesh(planeNode.mesh).primitives[0], frame);
        CHECK(plane.flags == PhongVariant::PointLights);
        CHECK(plane.key() != box.key());
    }

    TEST_CASE("phong variant: points and lines read no light and no surface feature") {
        requireGlContext();
        SceneBuilder builder;
        Material material = matteMaterial(glm::vec3(0.5f));
        material.doubleSided = true;
        const MaterialId id = builder.addMaterial(material);
        Primitive points;
        points.mode = PrimitiveMode::Points;
        points.positions = {glm::vec3(0.0f), glm::vec3(1.0f, 0.0f, 0.0f)};
        points.colors.assign(2, glm::vec4(1.0f));
        points.bounds.extend(glm::dvec3(0.0));
        points.bounds.extend(glm::dvec3(1.0, 0.0, 0.0));
        Primitive lines = points;
        lines.mode = PrimitiveMode::Lines;
        lines.colors.clear();
        builder.addMesh(points, id, glm::dvec3(0.0));
        builder.addMesh(lines, id, glm::dvec3(0.0));
        builder.addMesh(makeBox(glm::vec3(0.5f)), id, glm::dvec3(0.0));
        Scene scene = builder.finish();
        GpuScene gpuScene(scene);
        PhongVariant frame;
        frame.flags = PhongVariant::DirectionalLights | PhongVariant::ShutterVelocity |
                      PhongVariant::AdaptivePcf;
        frame.shadowMaps2D = 1;
        frame.constantLights = 1;
        auto variantOf = [&](size_t node) {
            const Node& n = scene.node(scene.meshNodes()[node]);
            return ForwardPhongPass::variantFor(gpuScene, gpuScene.mesh(n.mesh).primitives[0],
                                                frame);
        };
        const PhongVariant pointsVariant = variantOf(0);
        CHECK(pointsVariant.flags == (PhongVariant::PointsAndLines | PhongVariant::VertexColors |
                                      PhongVariant::ShutterVelocity));
        CHECK(pointsVariant.shadowMaps2D == 0);
        CHECK(pointsVariant.constantLights == 0);
        const PhongVariant linesVariant = variantOf(1);
        CHECK(linesVariant.flags == (PhongVariant::PointsAndLines | PhongVariant::ShutterVelocity));
        // The triangles of the same material keep every feature, and no POINTS_AND_LINES.
        const PhongVariant box = variantOf(2);
        CHECK(box.flags == (PhongVariant::DirectionalLights | PhongVariant::ShutterVelocity |
                            PhongVariant::AdaptivePcf | PhongVariant::DoubleSided));
        CHECK(box.shadowMaps2D == 1);
        for (const ShaderDefine& define : box.defines())
            CHECK(define.name != "POINTS_AND_LINES");

        ShaderLibrary library;
        const auto uniforms = uniformsOf(library, pointsVariant);
        INFO(names(uniforms));
        CHECK(samplerCount(uniforms) == 0);
        CHECK(find(uniforms, "uBaseColorFactor") != nullptr);
        CHECK(find(uniforms, "uCloseModelViewProjection") != nullptr); // velocity
        CHECK(find(uniforms, "uLightCount") == nullptr);
        CHECK(find(uniforms, "uSceneAmbient") == nullptr);
        CHECK(find(uniforms, "uMaterialEmission") == nullptr);
        CHECK(find(uniforms, "uMetallicFactor") == nullptr);
    }

} // TEST_SUITE
