#pragma once
// Internal to the loader: a data error with its message, caught at the loader's entry point
// and turned into LoadReport::error. It never escapes loadGltf().

#include <stdexcept>
#include <string>

namespace penumbra {

class LoadError : public std::runtime_error {
public:
    explicit LoadError(const std::string& message) : std::runtime_error(message) {}
};

} // namespace penumbra
