#pragma once
// Internal to the loader: a data error with its message, caught at the loader's entry point
// and turned into LoadReport::error. It never escapes loadGltf().
//
// A message names where the problem is, glTF object by index first ("mesh 2 primitive 0
// NORMAL"), then what is wrong with the offending value in it ("... 4 elements, but POSITION has
// 3"); loadGltf() prefixes the file name.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace penumbra {

class LoadError : public std::runtime_error {
public:
    explicit LoadError(const std::string& message) : std::runtime_error(message) {}
};

// How a message names a glTF object: "node 3".
inline std::string indexed(const char* kind, size_t index) {
    return std::string(kind) + " " + std::to_string(index);
}

} // namespace penumbra
