#pragma once
// Internal to the loader: glTF cameras (perspective and orthographic).

#include "Camera.h"

#include <tiny_gltf.h>

#include <string>
#include <vector>

namespace penumbra {

// Every camera of the model. A perspective yfov of pi or more is a warning and is clamped to
// 179 degrees. Throws LoadError naming the camera and the values for an unknown type, a yfov
// that is not positive, znear/zfar that give no depth range or a zero xmag/ymag.
[[nodiscard]] std::vector<Camera> importCameras(const tinygltf::Model& model,
                                                std::vector<std::string>& warnings);

} // namespace penumbra
