// docs/rendering.md quotes the renderer's limits in its prose and tables; this reads each one
// from where the code takes it (the settings schema, shaders/common/bindings.glsl, the cluster
// grid, the cascade and constant-light counts) and fails when the docs say another number.
// (The settings table itself is compared whole by "docs/rendering.md's settings table matches
// the settings schema", tests/scenetests/CMakeLists.txt.)
//
// Two kinds of check: a sentence built from the constants must stand in the docs, and every
// sentence of a given shape ("N point shadows per frame") must carry the constant, so a stale
// copy elsewhere in the file fails too.

#include "render/core/LightClusters.h"
#include "render/core/SettingsSchema.h"
#include "render/core/ShadowCascades.h"
#include "render/passes/PhongVariant.h"
#include "shaders/common/bindings.glsl"

#include <doctest/doctest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace penumbra;

namespace {

// The docs with every run of white space as one space, so a sentence matches wherever its
// lines break.
std::string readDoc() {
    std::ifstream in(PENUMBRA_RENDERING_DOC);
    REQUIRE_MESSAGE(in, "cannot read " PENUMBRA_RENDERING_DOC);
    std::stringstream text;
    text << in.rdbuf();
    return std::regex_replace(text.str(), std::regex(R"(\s+)"), " ");
}

std::string str(double value) {
    return formatSettingNumber(value);
}

const Setting& setting(const std::string& key) {
    const Setting* entry = findSetting(key);
    REQUIRE_MESSAGE(entry, "no setting " << key << " in the schema");
    return *entry;
}

// The default as the docs write it ("16"), from a default-built RenderSettings.
std::string defaultOf(const std::string& key) {
    return setting(key).shown(RenderSettings{});
}

struct Limits {
    int maps2D = MAX_SHADOW_MAPS_2D;
    int first2DUnit = TEXTURE_SHADOW_2D_FIRST;
    int singleCubes = MAX_SHADOW_CUBES;
    int firstCubeUnit = TEXTURE_SHADOW_CUBE_FIRST;
    int maxCascades = kMaxShadowCascades;
    int constantLights = PhongVariant::kMaxConstantLights;
    int tilesX = LightClusters::kTilesX, tilesY = LightClusters::kTilesY;
    int slices = LightClusters::kSlices;
};

// Every way the docs' limits can drift from the code, one line each; empty when they agree.
std::vector<std::string> limitDrift(const std::string& doc) {
    const Limits l;
    const Setting& pointShadows = setting("shadows.maxPointShadows");
    const std::string maxPointShadows = str(pointShadows.range.max);
    std::vector<std::string> drift;

    // Sentences that must stand in the docs, word for word.
    const std::vector<std::string> quoted = {
        // Pass 1's limits.
        "Limits: " + str(l.maps2D) + " directional/spot maps per frame (texture units " +
            str(l.first2DUnit) + "-" + str(l.first2DUnit + l.maps2D - 1),
        "`shadows.maxPointShadows` point lights (default " + defaultOf("shadows.maxPointShadows") +
            ", `" + pointShadows.cliFlag + "`, " + pointShadows.allowed() + ")",
        "Up to " + str(l.singleCubes) + " shadowed point lights each keep a cube texture of " +
            "their own (units " + str(l.firstCubeUnit) + "-" +
            str(l.firstCubeUnit + l.singleCubes - 1) + ")",
        // The define table.
        "the frame's shadow maps, 0.." + str(l.maps2D) + " and 0.." + str(l.singleCubes) + " (0.." +
            maxPointShadows + " with `SHADOW_CUBE_ARRAY`)",
        "| `SHADOW_CASCADES` | `phong` | 2.." + str(l.maxCascades) + ":",
        "(`shadows.cascades` 2.." + str(l.maxCascades) + ")",
        "the frame has 1.." + str(l.constantLights) +
            " lights (`PhongVariant::kMaxConstantLights`)",
        // Clustered light lists.
        "`RenderSettings::clusteredLightThreshold` (default " +
            defaultOf("clusteredLightThreshold") + "; 0 = never; `" +
            setting("clusteredLightThreshold").cliFlag + "`)",
        "the view is cut into " + str(l.tilesX) + " x " + str(l.tilesY) + " screen tiles x " +
            str(l.slices) + " depth slices",
        // Not done yet.
        "At most " + str(l.maps2D) + " directional/spot shadow maps and " + maxPointShadows +
            " point shadows per frame",
    };
    for (const std::string& text : quoted)
        if (doc.find(text) == std::string::npos)
            drift.push_back("docs/rendering.md does not say: \"" + text + "\"");

    // Every sentence of these shapes carries the code's number.
    struct Shape {
        const char* pattern; // its groups are the numbers
        std::vector<std::string> expected;
    };
    const std::vector<Shape> shapes = {
        {R"((\d+) point shadow(?: map)?s per frame)", {maxPointShadows}},
        {R"((\d+) directional/spot (?:shadow )?maps)", {str(l.maps2D)}},
        {R"(more than (\d+) point shadows)", {str(l.singleCubes)}},
        {R"((\d+) x (\d+) screen tiles x (\d+) depth slices)",
         {str(l.tilesX), str(l.tilesY), str(l.slices)}},
        {R"((\d+) x (\d+) x (\d+) clusters)", {str(l.tilesX), str(l.tilesY), str(l.slices)}},
        {R"(`shadows.cascades` 2\.\.(\d+))", {str(l.maxCascades)}},
    };
    for (const Shape& shape : shapes) {
        const std::regex pattern(shape.pattern);
        for (auto m = std::sregex_iterator(doc.begin(), doc.end(), pattern);
             m != std::sregex_iterator(); ++m)
            for (size_t g = 0; g < shape.expected.size(); ++g)
                if ((*m)[g + 1].str() != shape.expected[g])
                    drift.push_back("docs/rendering.md says \"" + m->str() + "\": the code has " +
                                    shape.expected[g] + " where it says " + (*m)[g + 1].str());
    }
    return drift;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const size_t at = text.find(from);
    REQUIRE_MESSAGE(at != std::string::npos, "the docs no longer contain \"" << from << "\"");
    return text.replace(at, from.size(), to);
}

bool mentions(const std::vector<std::string>& drift, const std::string& part) {
    for (const std::string& line : drift)
        if (line.find(part) != std::string::npos)
            return true;
    return false;
}

} // namespace

TEST_CASE("docs/rendering.md quotes the shadow, cluster and light limits the code has") {
    const std::vector<std::string> drift = limitDrift(readDoc());
    for (const std::string& line : drift)
        MESSAGE(line);
    CHECK(drift.empty());
}

TEST_CASE("docs/rendering.md's limits check fails on stale numbers") {
    const std::string doc = readDoc();
    REQUIRE(limitDrift(doc).empty());
    SUBCASE("the old \"4 point shadow maps per frame\"") {
        const std::string stale =
            replaced(doc, "At most 8 directional/spot shadow maps and 128 point shadows per frame",
                     "At most 8 directional/spot and 4 point shadow maps per frame");
        const std::vector<std::string> drift = limitDrift(stale);
        CHECK(
            mentions(drift, "\"4 point shadow maps per frame\": the code has 128 where it says 4"));
        CHECK(mentions(drift, "does not say: \"At most 8 directional/spot shadow maps and 128"));
    }
    SUBCASE("a cluster grid of 24 slices") {
        const std::string stale = doc + "\nThe lists cover 16 x 9 x 24 clusters.\n";
        CHECK(mentions(limitDrift(stale), "\"16 x 9 x 24 clusters\": the code has 48 where it "
                                          "says 24"));
    }
    SUBCASE("a point-shadow range the schema does not have") {
        const std::string stale =
            replaced(doc, "`--max-point-shadows`, 0..128)", "`--max-point-shadows`, 0..64)");
        CHECK(mentions(limitDrift(stale), "does not say: \"`shadows.maxPointShadows` point "
                                          "lights (default 16, `--max-point-shadows`, 0..128)\""));
    }
}
