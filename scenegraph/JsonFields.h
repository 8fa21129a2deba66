#pragma once
// Helpers shared by the project's own JSON formats (camera paths, scene-test suites): one
// error type that carries its location, a short rendering of an offending value, the
// unknown-field check that catches typos, and typed readers whose errors all read
// "<where>field 'NAME': expected ..., got VALUE". Header-only: each user links nlohmann_json.

#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra::json_fields {

// Thrown inside a parser with the location already in the message; the parser's entry point
// catches it and reports it the way its API does.
struct FormatError {
    std::string message;
};

[[noreturn]] inline void fail(const std::string& where, const std::string& what) {
    throw FormatError{where + what};
}

// The value as JSON text, cut to 60 characters for messages.
inline std::string shown(const nlohmann::json& value) {
    std::string text = value.dump();
    return text.size() > 60 ? text.substr(0, 57) + "..." : text;
}

inline void rejectUnknownFields(const nlohmann::json& object, const std::set<std::string>& known,
                                const std::string& where) {
    for (const auto& [name, value] : object.items())
        if (!known.count(name))
            fail(where, "unknown field '" + name + "' (a typo?)");
}

// --- typed readers of one field's value -------------------------------------------------------

inline std::string expected(std::string_view field, std::string_view what,
                            const nlohmann::json& value) {
    return "field '" + std::string(field) + "': expected " + std::string(what) + ", got " +
           shown(value);
}

inline double asNumber(const nlohmann::json& value, std::string_view field,
                       const std::string& where) {
    if (!value.is_number())
        fail(where, expected(field, "a number", value));
    return value.get<double>();
}

inline bool asBoolean(const nlohmann::json& value, std::string_view field,
                      const std::string& where) {
    if (!value.is_boolean())
        fail(where, expected(field, "true or false", value));
    return value.get<bool>();
}

inline std::string asText(const nlohmann::json& value, std::string_view field,
                          const std::string& where) {
    if (!value.is_string() || value.get<std::string>().empty())
        fail(where, expected(field, "a non-empty string", value));
    return value.get<std::string>();
}

// An array of exactly `count` numbers; `what` names it in the error ("[r, g, b]").
inline std::vector<double> asNumbers(const nlohmann::json& value, std::string_view field,
                                     size_t count, const std::string& where,
                                     std::string_view what = {}) {
    bool ok = value.is_array() && value.size() == count;
    for (size_t i = 0; ok && i < count; ++i)
        ok = value[i].is_number();
    if (!ok)
        fail(where, expected(field,
                             what.empty() ? "an array of " + std::to_string(count) + " numbers"
                                          : std::string(what),
                             value));
    return value.get<std::vector<double>>();
}

// One of the names in `names` (the front ends' shared tables, e.g. pcfModeNames()).
template <typename Enum>
Enum asChoice(const nlohmann::json& value, std::string_view field,
              const std::map<std::string, Enum>& names, const std::string& where) {
    if (value.is_string())
        if (auto it = names.find(value.get<std::string>()); it != names.end())
            return it->second;
    std::string allowed;
    for (const auto& [name, e] : names)
        allowed += (allowed.empty() ? "" : ", ") + ("\"" + name + "\"");
    fail(where, expected(field, "one of " + allowed, value));
}

} // namespace penumbra::json_fields
