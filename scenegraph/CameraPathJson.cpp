#include "CameraPathJson.h"

#include "JsonFields.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace penumbra {

namespace {

using nlohmann::json;

using json_fields::fail;
using json_fields::rejectUnknownFields;
using json_fields::shown;

// Readers of a field that must be present (the callers check optional ones first).
double number(const json& object, const char* field, const std::string& where) {
    return json_fields::asNumber(object.at(field), field, where);
}

std::vector<double> numbers(const json& object, const char* field, size_t count,
                            const std::string& where) {
    return json_fields::asNumbers(object.at(field), field, count, where);
}

glm::dvec3 vec3(const json& object, const char* field, const std::string& where) {
    const std::vector<double> v = numbers(object, field, 3, where);
    return {v[0], v[1], v[2]};
}

template <typename Enum>
Enum choice(const json& object, const char* field, const std::map<std::string, Enum>& names,
            const std::string& where) {
    return json_fields::asChoice(object.at(field), field, names, where);
}

const std::map<std::string, OrientationBlend> kOrientationNames{
    {"slerp", OrientationBlend::Slerp},
    {"squad", OrientationBlend::Squad},
    {"look-at", OrientationBlend::LookAt}};
const std::map<std::string, PathEnds> kEndNames{{"clamp", PathEnds::Clamp},
                                                {"loop", PathEnds::Loop}};

std::pair<std::vector<CameraKeyframe>, CameraPathOptions> parse(const json& root) {
    if (!root.is_object())
        fail("", "expected a JSON object with \"keyframes\", got " + shown(root));
    rejectUnknownFields(root,
                        {"version", "orientation", "ends", "constantSpeed", "easeIn", "easeOut",
                         "znear", "zfar", "keyframes", "description"},
                        "");
    if (root.contains("version") && root["version"] != 1)
        fail("", "field 'version': only version 1 is known, got " + shown(root["version"]));
    CameraPathOptions options;
    if (root.contains("orientation"))
        options.orientation = choice(root, "orientation", kOrientationNames, "");
    if (root.contains("ends"))
        options.ends = choice(root, "ends", kEndNames, "");
    if (root.contains("constantSpeed")) {
        if (!root["constantSpeed"].is_boolean())
            fail("", "field 'constantSpeed': expected true or false, got " +
                         shown(root["constantSpeed"]));
        options.constantSpeed = root["constantSpeed"].get<bool>();
    }
    if (root.contains("easeIn"))
        options.easeIn = number(root, "easeIn", "");
    if (root.contains("easeOut"))
        options.easeOut = number(root, "easeOut", "");
    if (root.contains("znear"))
        options.znear = number(root, "znear", "");
    if (root.contains("zfar"))
        options.zfar = number(root, "zfar", "");

    if (!root.contains("keyframes") || !root["keyframes"].is_array())
        fail("", "field 'keyframes': expected an array of keyframes");
    std::vector<CameraKeyframe> keys;
    double yfov = CameraKeyframe{}.yfov;
    for (size_t i = 0; i < root["keyframes"].size(); ++i) {
        const json& entry = root["keyframes"][i];
        const std::string where = "keyframe " + std::to_string(i) + ": ";
        if (!entry.is_object())
            fail(where, "expected an object, got " + shown(entry));
        rejectUnknownFields(entry, {"time", "position", "target", "up", "rotation", "yfov"}, where);
        for (const char* required : {"time", "position"})
            if (!entry.contains(required))
                fail(where, std::string("field '") + required + "' is missing");
        CameraKeyframe key;
        key.time = number(entry, "time", where);
        key.position = vec3(entry, "position", where);
        const bool hasTarget = entry.contains("target"), hasRotation = entry.contains("rotation");
        if (hasTarget == hasRotation)
            fail(where, "give exactly one of 'target' (look at) and 'rotation' (quaternion x y "
                        "z w)");
        if (hasTarget) {
            key.target = vec3(entry, "target", where);
            if (entry.contains("up"))
                key.up = vec3(entry, "up", where);
        } else {
            if (entry.contains("up"))
                fail(where, "field 'up' only goes with 'target'");
            const std::vector<double> q = numbers(entry, "rotation", 4, where);
            key.orientation = glm::dquat(q[3], q[0], q[1], q[2]); // glTF order x y z w
        }
        if (entry.contains("yfov"))
            yfov = number(entry, "yfov", where); // later keys inherit it
        key.yfov = yfov;
        keys.push_back(key);
    }
    return {std::move(keys), options};
}

} // namespace

std::optional<CameraPath> parseCameraPath(const std::string& text, const std::string& source,
                                          std::string& error) {
    json root;
    try {
        root = json::parse(text);
    } catch (const json::parse_error& e) {
        error = source + ": not valid JSON: " + e.what();
        return std::nullopt;
    }
    try {
        auto [keys, options] = parse(root);
        std::string pathError;
        std::optional<CameraPath> path = CameraPath::create(std::move(keys), options, pathError);
        if (!path)
            error = source + ": " + pathError;
        return path;
    } catch (const json_fields::FormatError& e) {
        error = source + ": " + e.message;
    } catch (const json::exception& e) {
        error = source + ": " + e.what();
    }
    return std::nullopt;
}

std::optional<CameraPath> loadCameraPath(const std::filesystem::path& file, std::string& error) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        error = file.string() + ": cannot open the camera path";
        return std::nullopt;
    }
    std::ostringstream text;
    text << in.rdbuf();
    return parseCameraPath(text.str(), file.string(), error);
}

std::string cameraPathToJson(const CameraPath& path) {
    const CameraPathOptions& options = path.options();
    auto nameOf = [](const auto& names, auto value) {
        for (const auto& [name, v] : names)
            if (v == value)
                return name;
        return std::string();
    };
    json root;
    root["version"] = 1;
    root["orientation"] = nameOf(kOrientationNames, options.orientation);
    root["ends"] = nameOf(kEndNames, options.ends);
    root["constantSpeed"] = options.constantSpeed;
    root["easeIn"] = options.easeIn;
    root["easeOut"] = options.easeOut;
    if (options.znear)
        root["znear"] = *options.znear;
    if (options.zfar)
        root["zfar"] = *options.zfar;
    json keys = json::array();
    for (const CameraKeyframe& key : path.keyframes()) {
        json entry;
        entry["time"] = key.time;
        entry["position"] = {key.position.x, key.position.y, key.position.z};
        if (key.target) {
            entry["target"] = {key.target->x, key.target->y, key.target->z};
            entry["up"] = {key.up.x, key.up.y, key.up.z};
        } else {
            const glm::dquat& q = key.orientation;
            entry["rotation"] = {q.x, q.y, q.z, q.w};
        }
        entry["yfov"] = key.yfov;
        keys.push_back(entry);
    }
    root["keyframes"] = keys;
    return root.dump(2) + "\n";
}

std::string saveCameraPath(const std::filesystem::path& file, const CameraPath& path) {
    std::ofstream out(file, std::ios::binary);
    if (out << cameraPathToJson(path); !out)
        return file.string() + ": cannot write the camera path";
    return {};
}

} // namespace penumbra
