#pragma once
// Helpers shared by the project's own JSON formats (camera paths, scene-test suites): one
// error type that carries its location, a short rendering of an offending value, and the
// unknown-field check that catches typos. Header-only: each user links nlohmann_json itself.

#include <nlohmann/json.hpp>

#include <set>
#include <string>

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

} // namespace penumbra::json_fields
