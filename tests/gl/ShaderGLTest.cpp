// Shader files: #include and #line mapping (pure text, no context needed), and the errors a
// broken shader gives once the driver sees it.

#include "GlTestContext.h"

#include "render/core/ShaderSource.h"
#include "render/gl/ShaderLibrary.h"

#include "render/passes/PhongVariant.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

using namespace penumbra;
using namespace penumbra::test;

namespace {

// A fresh folder under the system temp folder, filled with the given files.
std::filesystem::path writeShaderFolder(const char* name,
                                        std::vector<std::pair<std::string, std::string>> files) {
    const auto root =
        std::filesystem::temp_directory_path() / ("penumbra-shaders-" + std::string(name));
    std::filesystem::remove_all(root);
    for (const auto& [file, text] : files) {
        std::filesystem::create_directories((root / file).parent_path());
        std::ofstream(root / file) << text;
    }
    return root;
}

} // namespace

TEST_SUITE("render_core") {

    TEST_CASE("ShaderSource: includes are expanded with #line markers and defines come first") {
        const auto root = writeShaderFolder(
            "include",
            {{"main.frag", "// main\n#include \"common/a.glsl\"\nvoid main() {}\n"},
             {"common/a.glsl", "#include \"common/b.glsl\"\nfloat a() { return b(); }\n"},
             {"common/b.glsl", "float b() { return 1.0; }\n"}});
        std::string error;
        auto source =
            ShaderSource::load(root, "main.frag", {{"PCF_MODE", "3"}, {"FLAG", ""}}, error);
        REQUIRE_MESSAGE(source, error);
        CHECK(source->files() ==
              std::vector<std::string>{"main.frag", "common/a.glsl", "common/b.glsl"});
        CHECK(source->text() == "#version 450 core\n#define PCF_MODE 3\n#define FLAG\n"
                                "#line 1 0\n// main\n"
                                "#line 1 1\n"
                                "#line 1 2\nfloat b() { return 1.0; }\n"
                                "#line 2 1\nfloat a() { return b(); }\n"
                                "#line 3 0\nvoid main() {}\n");
    }

    TEST_CASE("ShaderSource: driver messages are mapped back to file and line") {
        const auto root = writeShaderFolder(
            "map", {{"main.frag", "#include \"common/a.glsl\"\n"}, {"common/a.glsl", "x\n"}});
        std::string error;
        auto source = ShaderSource::load(root, "main.frag", {}, error);
        REQUIRE(source);
        CHECK(source->describeLocations("1:7(3): error: syntax error\n") ==
              "common/a.glsl:7: 1:7(3): error: syntax error\n");
        CHECK(source->describeLocations("0(12) : error C0000: bad\n") ==
              "main.frag:12: 0(12) : error C0000: bad\n");
    }

    TEST_CASE(
        "ShaderSource: a missing include, a malformed one and a cycle are errors with a place") {
        const auto root =
            writeShaderFolder("errors", {{"missing.frag", "\n#include \"common/nope.glsl\"\n"},
                                         {"malformed.frag", "#include <common/a.glsl>\n"},
                                         {"cycle.frag", "#include \"common/c1.glsl\"\n"},
                                         {"common/c1.glsl", "#include \"common/c2.glsl\"\n"},
                                         {"common/c2.glsl", "#include \"common/c1.glsl\"\n"}});
        std::string error;
        CHECK_FALSE(ShaderSource::load(root, "missing.frag", {}, error));
        CHECK(error.find("missing.frag:2: cannot open included file") == 0);
        CHECK_FALSE(ShaderSource::load(root, "malformed.frag", {}, error));
        CHECK(error.find("malformed.frag:1: malformed #include") == 0);
        CHECK_FALSE(ShaderSource::load(root, "cycle.frag", {}, error));
        CHECK(error == "common/c2.glsl:1: #include \"common/c1.glsl\" forms a cycle");
        CHECK_FALSE(ShaderSource::load(root, "absent.frag", {}, error));
        CHECK(error.find("cannot open shader file") == 0);
    }

} // TEST_SUITE

TEST_SUITE("gl") {

    TEST_CASE("a broken shader reports its file, line and the driver's log") {
        requireGlContext();
        const auto root = writeShaderFolder(
            "broken", {{"ok.vert", "void main() { gl_Position = vec4(0.0); }\n"},
                       {"broken.frag", "out vec4 color;\n#include \"common/bad.glsl\"\n"
                                       "void main() { color = vec4(shade()); }\n"},
                       {"common/bad.glsl", "float shade() {\n    return 1.0\n}\n"}});
        ShaderLibrary library(root);
        std::string message;
        try {
            library.get("ok.vert", "broken.frag");
        } catch (const ShaderError& e) {
            message = e.what();
        }
        INFO(message);
        CHECK(message.find("shader compile failed") == 0);
        CHECK(message.find("fragment stage broken.frag") != std::string::npos);
        // The missing semicolon is reported on line 3 of the included file (Mesa names the line
        // where the parser stops), with the driver's own text after it.
        CHECK(message.find("common/bad.glsl:3: ") != std::string::npos);
        CHECK(message.find("error") != std::string::npos);
    }

    TEST_CASE("every shipped shader program compiles and links") {
        requireGlContext();
        ShaderLibrary library;
        for (int pcf = 0; pcf <= int(PcfMode::Nearest); ++pcf) {
            CHECK_NOTHROW(
                library.get("phong.vert", "phong.frag", {{"PCF_MODE", std::to_string(pcf)}}));
            // The one PCF kernel over every kind of map: 2D maps beside cube maps or the cube
            // array, with and without the early-out (compiled only where there are maps), and
            // each kind alone.
            for (const char* adaptive : {"0", "1"}) {
                for (const char* cubeArray : {"0", "1"}) {
                    CAPTURE(pcf);
                    CAPTURE(adaptive);
                    CAPTURE(cubeArray);
                    const std::string cubes = std::string(cubeArray) == "1" ? "6" : "1";
                    CHECK_NOTHROW(library.get("phong.vert", "phong.frag",
                                              {{"DIRECTIONAL_LIGHTS", "1"},
                                               {"POINT_LIGHTS", "1"},
                                               {"SPOT_LIGHTS", "1"},
                                               {"PCF_MODE", std::to_string(pcf)},
                                               {"SHADOW_MAPS_2D", "2"},
                                               {"SHADOW_CUBES", cubes},
                                               {"SHADOW_CUBE_ARRAY", cubeArray},
                                               {"ADAPTIVE_PCF", adaptive}}));
                    CHECK_NOTHROW(library.get("phong.vert", "phong.frag",
                                              {{"POINT_LIGHTS", "1"},
                                               {"PCF_MODE", std::to_string(pcf)},
                                               {"SHADOW_CUBES", cubes},
                                               {"SHADOW_CUBE_ARRAY", cubeArray},
                                               {"ADAPTIVE_PCF", adaptive}}));
                }
                CHECK_NOTHROW(library.get("phong.vert", "phong.frag",
                                          {{"DIRECTIONAL_LIGHTS", "1"},
                                           {"PCF_MODE", std::to_string(pcf)},
                                           {"SHADOW_MAPS_2D", "1"},
                                           {"ADAPTIVE_PCF", adaptive}}));
            }
        }
        // Every variant flag on its own, and every per-material flag at once (each texture slot
        // and the per-pixel specular paths they share), through PhongVariant's own defines.
        using F = PhongVariant;
        const uint32_t materialFlags[] = {F::BaseColorTexture,
                                          F::EmissiveTexture,
                                          F::NormalMap,
                                          F::VertexColors,
                                          F::AlphaMask,
                                          F::AlphaBlend,
                                          F::Unlit,
                                          F::DoubleSided,
                                          F::MetallicRoughnessTexture,
                                          F::OcclusionTexture,
                                          F::SpecularTexture,
                                          F::SpecularColorTexture,
                                          F::Clearcoat,
                                          F::Clearcoat | F::ClearcoatNormalMap,
                                          F::Sheen,
                                          F::Transmission,
                                          F::DiffuseTransmission};
        const uint32_t frameFlags[] = {F::DirectionalLights, F::PointLights,        F::SpotLights,
                                       F::ShutterVelocity,   F::ShadowFactorOutput, F::AdaptivePcf,
                                       F::Skinning,          F::MorphTargets,       F::Instancing,
                                       F::ShadowCubeArray};
        uint32_t allMaterial = 0;
        for (uint32_t flag : materialFlags)
            allMaterial |= flag;
        std::vector<uint32_t> variants(std::begin(materialFlags), std::end(materialFlags));
        variants.insert(variants.end(), std::begin(frameFlags), std::end(frameFlags));
        variants.push_back(allMaterial & ~uint32_t(F::Unlit));
        variants.push_back((allMaterial & ~uint32_t(F::Unlit)) &
                           ~uint32_t(F::MetallicRoughnessTexture));
        for (uint32_t flags : variants) {
            PhongVariant variant;
            variant.flags = flags | F::DirectionalLights;
            variant.shadowMaps2D = 1;
            CAPTURE(flags);
            CHECK_NOTHROW(library.get("phong.vert", "phong.frag", variant.normalized().defines()));
        }
        CHECK_NOTHROW(library.get("shadow_depth.vert", "shadow_depth.frag"));
        for (const char* source : {"0", "1"})
            CHECK_NOTHROW(
                library.get("fullscreen.vert", "motion_blur.frag", {{"VELOCITY_SOURCE", source}}));
        CHECK_NOTHROW(library.get("motion_blur_tiles.vert", "motion_blur.frag"));
        CHECK_NOTHROW(library.get("fullscreen.vert", "motion_blur_tile_max.frag"));
        for (const char* mapping : {"0", "1", "2"})
            CHECK_NOTHROW(
                library.get("fullscreen.vert", "display.frag", {{"TONE_MAPPING", mapping}}));
    }

} // TEST_SUITE
