#include "render/sequence/SceneTestSuite.h"

#include "scenegraph/JsonFields.h"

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

glm::vec3 colour(const json& value, const std::string& field, const std::string& where) {
    const std::vector<double> c = json_fields::asNumbers(value, field, 3, where, "[r, g, b]");
    return {float(c[0]), float(c[1]), float(c[2])};
}

// Settings and tolerances of a case: the suite's "defaults" first, then the case's own fields.
void applySettings(const json& object, RenderSettings& s, const std::string& where) {
    rejectUnknownFields(object,
                        {"width", "height", "shadows", "shadowSize", "pcf", "motionBlur", "shutter",
                         "blurSamples", "maxBlur", "velocity", "exposure", "toneMapping", "ambient",
                         "background", "defaultLight"},
                        where + "settings: ");
    const std::string at = where + "settings: ";
    for (const auto& [key, value] : object.items()) {
        if (key == "width")
            s.width = int(asNumber(value, key, at));
        else if (key == "height")
            s.height = int(asNumber(value, key, at));
        else if (key == "shadows")
            s.shadows.enabled = asBoolean(value, key, at);
        else if (key == "shadowSize")
            s.shadows.mapSize = int(asNumber(value, key, at));
        else if (key == "pcf")
            s.shadows.pcf = asChoice(value, key, pcfModeNames(), at);
        else if (key == "motionBlur")
            s.motionBlur.enabled = asBoolean(value, key, at);
        else if (key == "shutter")
            s.motionBlur.shutter = float(asNumber(value, key, at));
        else if (key == "blurSamples")
            s.motionBlur.samples = int(asNumber(value, key, at));
        else if (key == "maxBlur")
            s.motionBlur.maxBlurPixels = float(asNumber(value, key, at));
        else if (key == "velocity")
            s.motionBlur.source = asChoice(value, key, velocitySourceNames(), at);
        else if (key == "exposure")
            s.exposure = float(asNumber(value, key, at));
        else if (key == "toneMapping")
            s.toneMapping = asChoice(value, key, toneMappingNames(), at);
        else if (key == "ambient")
            s.ambient = colour(value, key, at);
        else if (key == "background")
            s.clearColor = glm::vec4(colour(value, key, at), 1.0f);
        else if (key == "defaultLight")
            s.defaultLight = asBoolean(value, key, at);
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

void applyCaseFields(const json& object, SceneTestCase& c, const std::filesystem::path& folder,
                     const std::string& where) {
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
        } else if (key == "times") {
            if (!value.is_array() || value.empty())
                fail(where,
                     "field 'times': expected a non-empty array of seconds, got " + shown(value));
            c.times.clear();
            for (const json& t : value)
                c.times.push_back(asNumber(t, "times", where));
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
        } else {
            fail(where, "unknown field '" + key + "' (a typo?)");
        }
    }
}

} // namespace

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
        if (root.contains("defaults")) {
            if (!root["defaults"].is_object())
                fail("", "field 'defaults': expected an object");
            json d = root["defaults"];
            for (const char* perCase : {"name", "reference"})
                if (d.contains(perCase))
                    fail("defaults: ", std::string("field '") + perCase +
                                           "' belongs to each case, not to the defaults");
            applyCaseFields(d, defaults, folder, "defaults: ");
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
            // Settings and tolerances merge field by field with the defaults; the rest replaces.
            applyCaseFields(entry, c, folder, where);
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
