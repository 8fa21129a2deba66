// The settings schema's front ends agree: every entry reaches the same RenderSettings value
// through the command line (apps/common/SettingsOptions.h) and through a suite file's
// "settings" (render/sequence/SceneTestSuite.cpp), values out of range give the schema's message
// in both, and the flags and names users already type keep working.

#include "render/core/SettingsSchema.h"
#include "common/SettingsOptions.h"
#include "render/core/RenderPresets.h"
#include "render/sequence/SceneTestSuite.h"

#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <vector>

using namespace penumbra;

namespace {

// A value other than the default, for one entry: the command-line words and the suite's JSON.
struct OtherValue {
    std::vector<std::string> cli; // after the flag
    nlohmann::json json;
};

OtherValue otherValue(const Setting& s) {
    const RenderSettings defaults;
    switch (s.kind) {
    case SettingKind::Flag:
        return {{}, s.get(defaults) == 0.0};
    case SettingKind::Integer:
    case SettingKind::Real: {
        // The range's end that is not the default.
        const double v = s.get(defaults) != s.range.max ? s.range.max : s.range.min;
        const std::string text = formatSettingNumber(v);
        return {{text}, v};
    }
    case SettingKind::Choice: {
        for (const SettingChoice& c : s.choices)
            if (c.value != int(s.get(defaults)))
                return {{c.name}, c.name};
        break;
    }
    case SettingKind::Colour:
        return {{"0.25", "0.5", "0.75"}, {0.25, 0.5, 0.75}};
    case SettingKind::PerLightSizes:
        return {{"1=2048"}, {{"1", 2048}}};
    }
    FAIL("no other value for ", s.key);
    return {};
}

// Parses a command line the way the programs do; the error message, or "" with `settings` set.
std::string parseCli(std::vector<std::string> args, RenderSettings& settings) {
    CLI::App app;
    addSettingOptions(app, settings);
    args.insert(args.begin(), "penumbra-render");
    std::vector<char*> argv;
    for (std::string& arg : args)
        argv.push_back(arg.data());
    try {
        app.parse(int(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        return e.what();
    }
    return {};
}

// One suite case with these settings; the parser's error, or "" with `settings` set.
std::string parseSuite(const nlohmann::json& caseSettings, RenderSettings& settings) {
    const nlohmann::json suite = {{"cases",
                                   {{{"name", "c"},
                                     {"scene", "s.gltf"},
                                     {"reference", "r.png"},
                                     {"settings", caseSettings}}}}};
    std::string error;
    std::optional<SceneTestSuite> parsed = parseSceneTestSuite(suite.dump(), "/s/s.json", error);
    if (parsed)
        settings = parsed->cases.at(0).settings;
    return error;
}

// Every schema entry's value, as the docs show it: two settings agree when these do.
std::vector<std::string> allValues(const RenderSettings& settings) {
    std::vector<std::string> values;
    for (const Setting& s : settingsSchema())
        values.push_back(s.key + "=" + s.shown(settings));
    return values;
}

} // namespace

TEST_SUITE("settings schema") {

    TEST_CASE("every entry round-trips through the CLI and the suite parser to the same value") {
        const RenderSettings defaults;
        size_t checked = 0;
        for (const Setting& s : settingsSchema()) {
            if (s.cliFlag.empty() || s.jsonKey.empty())
                continue;
            CAPTURE(s.key);
            const OtherValue other = otherValue(s);
            std::vector<std::string> args{s.cliFlag};
            args.insert(args.end(), other.cli.begin(), other.cli.end());
            RenderSettings fromCli, fromSuite;
            REQUIRE(parseCli(args, fromCli) == "");
            REQUIRE(parseSuite({{s.jsonKey, other.json}}, fromSuite) == "");
            CHECK(s.shown(fromCli) != s.shown(defaults)); // the flag did something
            CHECK(allValues(fromCli) == allValues(fromSuite));
            ++checked;
        }
        // Every entry but the reference's debug output is in both front ends.
        CHECK(checked == settingsSchema().size() - 1);
    }

    TEST_CASE("the front ends write the members the flags name") {
        RenderSettings s;
        REQUIRE(parseCli({"--pcf",
                          "POISSON",
                          "--velocity",
                          "shutter",
                          "--depth",
                          "24",
                          "--no-reversed-z",
                          "--no-adaptive-pcf",
                          "--blur-tile",
                          "0",
                          "--blur-taps-per-pixel",
                          "0.5",
                          "--ambient",
                          "0.2",
                          "--background",
                          "1",
                          "0.5",
                          "0.25",
                          "--light-shadow-size",
                          "2=512",
                          "--no-skip",
                          "--blur-separate",
                          "--spot-falloff",
                          "linear",
                          "--specular-lobes",
                          "2"},
                         s) == "");
        CHECK((s.shadows.pcf == PcfMode::Poisson)); // choices ignore case, as before
        CHECK((s.motionBlur.source == VelocitySource::Shutter));
        CHECK((s.depth.format == DepthFormat::Fixed24));
        CHECK_FALSE(s.depth.reversedZ);
        CHECK_FALSE(s.shadows.adaptivePcf);
        CHECK(s.motionBlur.tileSize == 0);
        CHECK(s.motionBlur.tapsPerPixel == 0.5f);
        CHECK(s.ambient == glm::vec3(0.2f));
        CHECK(s.clearColor == glm::vec4(1.0f, 0.5f, 0.25f, 1.0f));
        CHECK(s.shadows.mapSizePerLight == std::vector<int>{0, 0, 512});
        CHECK_FALSE(s.skipUnneededWork);
        CHECK_FALSE(s.motionBlur.fuseWithDisplay);
        CHECK((s.spotFalloff == SpotFalloff::Linear));
        CHECK(s.specularLobes == 2);

        RenderSettings j;
        REQUIRE(parseSuite({{"pcf", "grid64"},
                            {"motionBlur", false},
                            {"ambient", 0.5},
                            {"lightShadowSize", {{"0", 256}}},
                            {"blurBilinearTaps", false},
                            {"specularLobes", 2}},
                           j) == "");
        CHECK((j.shadows.pcf == PcfMode::Grid64));
        CHECK_FALSE(j.motionBlur.enabled);
        CHECK(j.ambient == glm::vec3(0.5f));
        CHECK(j.shadows.mapSizePerLight == std::vector<int>{256});
        CHECK_FALSE(j.motionBlur.bilinearTaps);
        CHECK(j.specularLobes == 2);
    }

    TEST_CASE(
        "a value out of range gives the schema's message on the command line and in a suite") {
        for (const Setting& s : settingsSchema()) {
            if (s.kind != SettingKind::Integer && s.kind != SettingKind::Real)
                continue;
            CAPTURE(s.key);
            const double bad = s.range.max * 2 + 1;
            const std::string message = s.rangeError(bad);
            REQUIRE(message == s.key + " = " + formatSettingNumber(bad) + " is outside " +
                                   formatSettingNumber(s.range.min) + ".." +
                                   formatSettingNumber(s.range.max));
            RenderSettings settings;
            // (An entry without a flag or suite key is checked by validate() alone.)
            if (!s.cliFlag.empty())
                CHECK(parseCli({s.cliFlag, formatSettingNumber(bad)}, settings) ==
                      s.cliFlag + ": " + message);
            if (!s.jsonKey.empty())
                CHECK(parseSuite({{s.jsonKey, bad}}, settings) ==
                      "/s/s.json: case 0 (c): settings: " + message);
            RenderSettings direct;
            s.set(direct, bad);
            CHECK(direct.validate() == message);
        }
        RenderSettings settings;
        CHECK(parseCli({"--shadow-size", "0"}, settings) ==
              "--shadow-size: shadows.mapSize = 0 is outside 1..8192");
        CHECK(parseCli({"--blur-tile", "2"}, settings) ==
              "--blur-tile: motionBlur.tileSize = 2 is outside 4..256");
        CHECK(parseSuite({{"blurTapsPerPixel", 0.1}}, settings) ==
              "/s/s.json: case 0 (c): settings: motionBlur.tapsPerPixel = 0.1 is outside 0.25..16");
        CHECK(parseCli({"--light-shadow-size", "1=9000"}, settings) ==
              "--light-shadow-size: 1=9000: shadows.mapSizePerLight[i] = 9000 is outside 1..8192");
        CHECK(parseSuite({{"lightShadowSize", {{"1", 9000}}}}, settings) ==
              "/s/s.json: case 0 (c): settings: light 1: shadows.mapSizePerLight[i] = 9000 is "
              "outside 1..8192");
    }

    TEST_CASE("malformed values are refused with what was expected") {
        RenderSettings s;
        CHECK(parseCli({"--ambient", "0.1", "0.2"}, s) ==
              "--ambient: expected 1 value (grey) or 3 (r g b), got 2");
        CHECK(parseCli({"--background", "0.1"}, s).find("--background") != std::string::npos);
        CHECK(parseCli({"--ambient", "-1"}, s) == "--ambient: ambient must not be negative");
        CHECK(parseCli({"--light-shadow-size", "9:512"}, s) ==
              "--light-shadow-size: 9:512: expected LIGHT=SIZE (e.g. 1=2048)");
        CHECK(parseCli({"--pcf", "grid5"}, s) ==
              "--pcf: grid5 not in {hw,grid4,grid16,grid64,poisson,nearest}");
        CHECK(parseCli({"--velocity", "bogus"}, s) ==
              "--velocity: bogus not in {object,camera,shutter}");
        CHECK(parseCli({"--shadow-size", "512.5"}, s).find("Could not convert") !=
              std::string::npos);
        CHECK(parseSuite({{"shadowSize", 512.5}}, s) ==
              "/s/s.json: case 0 (c): settings: field 'shadowSize': expected a whole number, got "
              "512.5");
        CHECK(parseSuite({{"ambient", {0.1, 0.2}}}, s) ==
              "/s/s.json: case 0 (c): settings: field 'ambient': expected [r, g, b] or a grey "
              "number, got [0.1,0.2]");
        CHECK(parseSuite({{"pcfMode", "hw"}}, s) ==
              "/s/s.json: case 0 (c): settings: unknown field 'pcfMode' (a typo?)");
    }

    TEST_CASE("enum flags list their choices readably in --help") {
        RenderSettings settings;
        CLI::App app;
        addSettingOptions(app, settings);
        const std::string help = app.help();
        CHECK(help.find("{hw,grid4,grid16,grid64,poisson,nearest}") != std::string::npos);
        CHECK(help.find("{16,24,32f}") != std::string::npos);
        CHECK(help.find("grid16->") == std::string::npos); // no CLI11 "{grid16->2,...}" maps
    }

    TEST_CASE("the flags and suite keys from before the schema keep their spelling") {
        // penumbra-render's settings flags and the suite's settings keys as they were typed out
        // before the schema (apps/render/main.cpp, SceneTestSuite.cpp, docs).
        const std::set<std::string> oldFlags = {"--width",
                                                "--height",
                                                "--shutter",
                                                "--blur-samples",
                                                "--max-blur",
                                                "--velocity",
                                                "--no-blur",
                                                "--blur-taps-per-pixel",
                                                "--blur-tile",
                                                "--blur-nearest-taps",
                                                "--blur-separate",
                                                "--no-skip",
                                                "--no-shadows",
                                                "--depth",
                                                "--no-reversed-z",
                                                "--shadow-size",
                                                "--light-shadow-size",
                                                "--pcf",
                                                "--no-adaptive-pcf",
                                                "--poisson-radius",
                                                "--bias-constant",
                                                "--bias-slope",
                                                "--bias-units",
                                                "--bias-normal",
                                                "--spot-falloff",
                                                "--ambient",
                                                "--background",
                                                "--no-default-light",
                                                "--exposure",
                                                "--tonemap"};
        const std::set<std::string> oldJsonKeys = {
            "width",      "height",      "shadows",     "shadowSize", "pcf",
            "motionBlur", "shutter",     "blurSamples", "maxBlur",    "velocity",
            "exposure",   "toneMapping", "ambient",     "background", "defaultLight"};
        std::set<std::string> flags, jsonKeys;
        for (const Setting& s : settingsSchema()) {
            CHECK_MESSAGE((s.cliFlag.empty() || flags.insert(s.cliFlag).second), s.cliFlag);
            CHECK_MESSAGE((s.jsonKey.empty() || jsonKeys.insert(s.jsonKey).second), s.jsonKey);
        }
        for (const std::string& flag : oldFlags)
            CHECK_MESSAGE(flags.count(flag), flag);
        for (const std::string& key : oldJsonKeys)
            CHECK_MESSAGE(jsonKeys.count(key), key);
    }

    TEST_CASE("--preset applies first, explicit flags win over it") {
        RenderSettings s;
        REQUIRE(parseCli({"--pcf", "grid64", "--preset", "accurate"}, s) == "");
        CHECK((s.shadows.pcf == PcfMode::Grid64));
        CHECK(s.shadows.mapSize == 4096); // the preset's
        CHECK(s.motionBlur.samples == 16);
        CHECK(s.specularLobes == 2); // accurate: the tail lobe (docs/materials.md)
        RenderSettings lobes;
        REQUIRE(parseCli({"--preset", "accurate", "--specular-lobes", "1"}, lobes) == "");
        CHECK(lobes.specularLobes == 1);
    }

    TEST_CASE("the presets' specular lobes: the tail lobe only in accurate") {
        CHECK(withPreset(RenderSettings{}, Preset::Fast).specularLobes == 1);
        CHECK(withPreset(RenderSettings{}, Preset::Balanced).specularLobes == 1);
        CHECK(withPreset(RenderSettings{}, Preset::Accurate).specularLobes == 2);
        RenderSettings s;
        CHECK(s.specularLobes == 1); // the default draws exactly as before the setting
        s.specularLobes = 3;
        CHECK(s.validate() == "specularLobes = 3 is outside 1..2");
    }

    TEST_CASE("light indices are checked against the scene's lights") {
        RenderSettings s;
        s.shadows.mapSizePerLight = {0, 512};
        CHECK(checkLightIndices(s, 2) == "");
        CHECK(checkLightIndices(s, 1) ==
              "shadows.mapSizePerLight: light 1 but the scene has 1 light (0)");
        s.shadows.mapSizePerLight = {0, 0, 0, 0, 0, 0, 0, 0, 0, 512};
        CHECK(checkLightIndices(s, 2) ==
              "shadows.mapSizePerLight: light 9 but the scene has 2 lights (0..1)");
        CHECK(checkLightIndices(s, 0) ==
              "shadows.mapSizePerLight: light 9 but the scene has no lights");
        s.shadows.mapSizePerLight = {0, 0, 0}; // zeros are "the map size": no light needed
        CHECK(checkLightIndices(s, 0) == "");
    }

    TEST_CASE("the docs table has one row per entry with its default and flag") {
        const std::string table = settingsMarkdownTable();
        size_t rows = 0;
        for (size_t at = table.find('\n'); at != std::string::npos; at = table.find('\n', at + 1))
            ++rows;
        CHECK(rows == settingsSchema().size() + 2); // header and separator
        CHECK(
            table.find("| `shadows.mapSize` | 1024 | 1..8192 | `--shadow-size` | `shadowSize` |") !=
            std::string::npos);
        CHECK(table.find("| `motionBlur.tileSize` | 16 | 0 or 4..256 | `--blur-tile` |") !=
              std::string::npos);
        CHECK(table.find("| `specularLobes` | 1 | 1..2 | `--specular-lobes` | `specularLobes` |") !=
              std::string::npos);
        CHECK(table.find("| `shadows.pcf` | grid16 | hw, grid4, grid16, grid64, poisson, nearest "
                         "| `--pcf` | `pcf` |") != std::string::npos);
    }

} // TEST_SUITE
