#pragma once
// Internal to the loader: JSON numbers written with a fraction or exponent ("count": 3.0,
// "byteLength": 1.2e2) whose value is an integer. JSON has one number type, and the
// glTF-Validator accepts such a number wherever glTF wants an integer; nlohmann::json and
// tinygltf 2.7 keep them as floating point, which tinygltf refuses (or for an optional
// property, drops) where it wants an integer.

#include <nlohmann/json.hpp>

namespace penumbra {

// Turns every floating-point number of `doc` with an integral value (up to 2^53, where a
// double holds every integer) into an integer, except inside "extras" (the application's
// data, which the loader does not read) and except -0.0. A glTF property that wants a float
// reads an integer the same (tinygltf and the loader's extension readers take both).
void integralFloatsToIntegers(nlohmann::json& doc);

} // namespace penumbra
