#include "render/sequence/SceneTestSuite.h"

#include "render/core/SettingsSchema.h"
#include "scenegraph/JsonFields.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace penumbra {

namespace {

using nlohmann::json;

using json_fields::fail;
using json_fields::rejectUnknownFields;
using json_fields::shown;

using json_fields::asBoolean;
using json_fields::asChoice;
using json_fields::asNumber;
using json_fields::asText;

// One suite "settings" field into its schema entry, refused with the schema's range message.
void applySetting(const Setting& setting, const json& value, RenderSettings& s,
                  const std::string& at) {
    const std::string& key = setting.jsonKey;
    switch (setting.kind) {
    case SettingKind::Flag:
        setting.set(s, asBoolean(value, key, at));
        return;
    case SettingKind::Integer:
    case SettingKind::Real: {
        const double number = asNumber(value, key, at);
        if (setting.kind == SettingKind::Integer && number != std::floor(number))
            fail(at, json_fields::expected(key, "a whole number", value));
        // The schema's message names the setting, as validate() does for the whole case.
        if (std::string error = setting.rangeError(number); !error.empty())
            fail(at, error);
        setting.set(s, number);
        return;
    }
    case SettingKind::Choice: {
        std::map<std::string, int> names;
        for (const SettingChoice& c : setting.choices)
            names[c.name] = c.value;
        setting.set(s, asChoice(value, key, names, at));
        return;
    }
    case SettingKind::Colour: {
        const std::vector<double> c =
            setting.greyAllowed && value.is_number()
                ? std::vector<double>(3, value.get<double>())
                : json_fields::asNumbers(value, key, 3, at,
                                         setting.greyAllowed ? "[r, g, b] or a grey number"
                                                             : "[r, g, b]");
        if (setting.nonNegative && (c[0] < 0 || c[1] < 0 || c[2] < 0))
            fail(at, setting.key + " must not be negative");
        setting.setColour(s, glm::vec3(float(c[0]), float(c[1]), float(c[2])));
        return;
    }
    case SettingKind::PerLightSizes: {
        // {"LIGHT": SIZE, ...}, as the command line's LIGHT=SIZE.
        if (!value.is_object())
            fail(at, json_fields::expected(key, "an object of \"LIGHT\": SIZE", value));
        std::vector<int>& sizes = setting.perLightSizes(s);
        for (const auto& [light, size] : value.items()) {
            if (light.empty() || light.size() > 4 ||
                light.find_first_not_of("0123456789") != std::string::npos)
                fail(at, "field '" + key + "': '" + light + "' is not a light index");
            const double number = asNumber(size, key + "." + light, at);
            if (number != std::floor(number))
                fail(at, json_fields::expected(key + "." + light, "a whole number", size));
            if (std::string error = setting.rangeError(number); !error.empty())
                fail(at, "light " + light + ": " + error);
            const size_t index = std::stoul(light);
            if (sizes.size() <= index)
                sizes.resize(index + 1, 0);
            sizes[index] = int(number);
        }
        return;
    }
    }
}

// Settings of a case: the suite's "defaults" first, then the case's own fields.
void applySettings(const json& object, RenderSettings& s, const std::string& where) {
    const std::string at = where + "settings: ";
    for (const auto& [key, value] : object.items()) {
        const auto& schema = settingsSchema();
        const auto setting = std::find_if(schema.begin(), schema.end(), [&](const Setting& e) {
            return !e.jsonKey.empty() && e.jsonKey == key;
        });
        if (setting == schema.end())
            fail(at, "unknown field '" + key + "' (a typo?)");
        applySetting(*setting, value, s, at);
    }
}

void applyTolerances(const json& object, ComparisonTolerances& t, const std::string& where) {
    const std::string at = where + "tolerances: ";
    rejectUnknownFields(
        object, {"maxRmse", "minPsnr", "pixelThreshold", "maxOverThreshold", "maxDifference"}, at);
    for (const auto& [key, value] : object.items()) {
        const double v = asNumber(value, key, at);
        if (key != "minPsnr" && (v < 0.0 || v > 1.0))
            fail(at, "field '" + key + "': " + shown(value) + " is outside 0..1");
        if (key == "maxRmse")
            t.maxRmse = v;
        else if (key == "minPsnr")
            t.minPsnr = v;
        else if (key == "pixelThreshold")
            t.pixelThreshold = v;
        else if (key == "maxOverThreshold")
            t.maxOverThreshold = v;
        else if (key == "maxDifference")
            t.maxDifference = v;
    }
}

// A scene relative to the suite's folder, or under the Khronos sample models when it starts with
// "$PENUMBRA_SAMPLE_ASSETS/" (they live outside the repository).
std::filesystem::path scenePath(const std::string& value, const std::filesystem::path& folder,
                                const std::string& where) {
    const std::string prefix = "$PENUMBRA_SAMPLE_ASSETS/";
    if (value.rfind(prefix, 0) != 0)
        return folder / value;
    const char* root = std::getenv("PENUMBRA_SAMPLE_ASSETS");
    if (!root || !*root)
        fail(where, "field 'scene': '" + value +
                        "' needs the environment variable PENUMBRA_SAMPLE_ASSETS (the folder of "
                        "the glTF sample models), which is not set");
    return std::filesystem::path(root) / value.substr(prefix.size());
}

// "rendererTolerances": [{"renderer": "llvmpipe", "tolerances": {...}}, ...], each entry's
// tolerances over the case's own (which are known once the whole case is read).
void applyRendererTolerances(const json& list, SceneTestCase& c, const std::string& where) {
    c.rendererTolerances.clear();
    for (size_t i = 0; i < list.size(); ++i) {
        const json& entry = list[i];
        const std::string at = where + "rendererTolerances[" + std::to_string(i) + "]: ";
        if (!entry.is_object())
            fail(at,
                 "expected an object with \"renderer\" and \"tolerances\", got " + shown(entry));
        rejectUnknownFields(entry, {"renderer", "tolerances"}, at);
        if (!entry.contains("renderer") || !entry.contains("tolerances"))
            fail(at, "needs both 'renderer' and 'tolerances'");
        RendererTolerances r;
        r.renderer = asText(entry["renderer"], "renderer", at); // non-empty: "" would match all
        if (!entry["tolerances"].is_object())
            fail(at, "field 'tolerances': expected an object, got " + shown(entry["tolerances"]));
        r.tolerances = c.tolerances;
        applyTolerances(entry["tolerances"], r.tolerances, at);
        c.rendererTolerances.push_back(std::move(r));
    }
}

std::string lowerCase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char ch) { return char(std::tolower(ch)); });
    return text;
}

void applyCaseFields(const json& object, SceneTestCase& c, const std::filesystem::path& folder,
                     const std::string& where, json& rendererTolerances) {
    for (const auto& [key, value] : object.items()) {
        if (key == "name") {
            c.name = asText(value, key, where);
            if (!std::regex_match(c.name, std::regex("[A-Za-z0-9_.-]+")))
                fail(where,
                     "field 'name': '" + c.name +
                         "' may only use letters, digits, '_', '.' and '-' (it names files)");
        } else if (key == "scene") {
            c.scene = scenePath(asText(value, key, where), folder, where);
        } else if (key == "camera") {
            if (!value.is_number_integer() || value.get<int>() < -1)
                fail(where, "field 'camera': expected a camera index >= 0 or -1 (frame the "
                            "bounds), got " +
                                shown(value));
            c.camera = value.get<int>();
            c.cameraPath.clear(); // a case's camera overrides a path from the defaults
        } else if (key == "path") {
            c.cameraPath = folder / asText(value, key, where);
        } else if (key == "variant") {
            c.variant = asText(value, key, where); // checked against the scene as it runs
        } else if (key == "times") {
            if (!value.is_array() || value.empty())
                fail(where,
                     "field 'times': expected a non-empty array of seconds, got " + shown(value));
            c.times.clear();
            for (const json& t : value)
                c.times.push_back(asNumber(t, "times", where));
        } else if (key == "animation") {
            // The clips are checked against the case's scene when it runs (as lightShadowSize).
            if (value.is_number_integer() && value.get<long long>() >= 0)
                c.animation = std::to_string(value.get<long long>());
            else if (value.is_string() && !value.get<std::string>().empty())
                c.animation = value.get<std::string>();
            else
                fail(where, "field 'animation': expected \"all\", \"none\", a clip index or "
                            "names and indices separated by commas (\"0,Walk\"), got " +
                                shown(value));
        } else if (key == "fps") {
            c.fps = asNumber(value, key, where);
            if (!(c.fps > 0.0))
                fail(where, "field 'fps': " + shown(value) + " is not positive");
        } else if (key == "reference") {
            c.reference = folder / asText(value, key, where);
        } else if (key == "settings") {
            if (!value.is_object())
                fail(where, "field 'settings': expected an object, got " + shown(value));
            applySettings(value, c.settings, where);
        } else if (key == "tolerances") {
            if (!value.is_object())
                fail(where, "field 'tolerances': expected an object, got " + shown(value));
            applyTolerances(value, c.tolerances, where);
        } else if (key == "rendererTolerances") {
            if (!value.is_array())
                fail(where, "field 'rendererTolerances': expected an array, got " + shown(value));
            rendererTolerances = value; // read once the case's own tolerances are known
        } else {
            fail(where, "unknown field '" + key + "' (a typo?)");
        }
    }
}

} // namespace

const RendererTolerances* SceneTestCase::tolerancesFor(const std::string& renderer) const {
    const std::string name = lowerCase(renderer);
    for (const RendererTolerances& r : rendererTolerances)
        if (name.find(lowerCase(r.renderer)) != std::string::npos)
            return &r;
    return nullptr;
}

std::filesystem::path SceneTestCase::referenceFor(size_t index) const {
    if (times.size() <= 1)
        return reference;
    std::filesystem::path file = reference;
    return file.replace_filename(reference.stem().string() + "_" + std::to_string(index) +
                                 reference.extension().string());
}

std::string SceneTestCase::frameName(size_t index) const {
    std::ostringstream out;
    out << "t=" << times[index];
    return out.str();
}

std::string SceneTestCase::fileStem(size_t index) const {
    return times.size() <= 1 ? name : name + "_" + std::to_string(index);
}

std::optional<SceneTestSuite> parseSceneTestSuite(const std::string& text,
                                                  const std::filesystem::path& file,
                                                  std::string& error) {
    const std::string source = file.string() + ": ";
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        error = source + "not valid JSON: " + e.what();
        return std::nullopt;
    }
    try {
        if (!root.is_object())
            fail("", "expected an object with \"cases\"");
        rejectUnknownFields(root, {"name", "description", "defaults", "cases"}, "");
        SceneTestSuite suite;
        suite.file = file;
        suite.name =
            root.contains("name") ? asText(root["name"], "name", "") : file.stem().string();
        const std::filesystem::path folder = file.parent_path();
        SceneTestCase defaults;
        json defaultRendererTolerances = json::array();
        if (root.contains("defaults")) {
            if (!root["defaults"].is_object())
                fail("", "field 'defaults': expected an object");
            json d = root["defaults"];
            for (const char* perCase : {"name", "reference"})
                if (d.contains(perCase))
                    fail("defaults: ", std::string("field '") + perCase +
                                           "' belongs to each case, not to the defaults");
            applyCaseFields(d, defaults, folder, "defaults: ", defaultRendererTolerances);
        }
        if (!root.contains("cases") || !root["cases"].is_array() || root["cases"].empty())
            fail("", "field 'cases': expected a non-empty array of cases");
        std::set<std::string> names;
        for (size_t i = 0; i < root["cases"].size(); ++i) {
            const json& entry = root["cases"][i];
            std::string where = "case " + std::to_string(i) + ": ";
            if (!entry.is_object())
                fail(where, "expected an object, got " + shown(entry));
            if (entry.contains("name") && entry["name"].is_string())
                where =
                    "case " + std::to_string(i) + " (" + entry["name"].get<std::string>() + "): ";
            SceneTestCase c = defaults;
            // Settings and tolerances merge field by field with the defaults; the rest replaces
            // (rendererTolerances too, applied over the case's merged tolerances).
            json rendererTolerances = defaultRendererTolerances;
            applyCaseFields(entry, c, folder, where, rendererTolerances);
            applyRendererTolerances(rendererTolerances, c,
                                    entry.contains("rendererTolerances") ? where : "defaults: ");
            if (!entry.contains("name"))
                fail(where, "field 'name' is missing");
            if (c.scene.empty())
                fail(where, "field 'scene' is missing (in the case or in the defaults)");
            if (!entry.contains("reference"))
                fail(where, "field 'reference' is missing");
            if (entry.contains("path") && entry.contains("camera"))
                fail(where, "give 'camera' or 'path', not both");
            if (!names.insert(c.name).second)
                fail(where, "a second case named '" + c.name + "' (names must be unique)");
            if (std::string problem = c.settings.validate(); !problem.empty())
                fail(where, "settings: " + problem);
            suite.cases.push_back(std::move(c));
        }
        return suite;
    } catch (const json_fields::FormatError& e) {
        error = source + e.message;
    } catch (const json::exception& e) {
        error = source + e.what();
    }
    return std::nullopt;
}

std::optional<SceneTestSuite> loadSceneTestSuite(const std::filesystem::path& file,
                                                 std::string& error) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = file.string() + ": cannot open the suite file";
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseSceneTestSuite(text.str(), file, error);
}

} // namespace penumbra
