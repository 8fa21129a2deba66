#pragma once
// Internal to the loader: glTF cameras (perspective and orthographic).

#include "Camera.h"

#include <tiny_gltf.h>

#include <vector>

namespace penumbra {

// Every camera of the model. Throws LoadError naming the camera and the values for an unknown
// type, a yfov outside (0, pi), znear/zfar that give no depth range or a zero xmag/ymag.
[[nodiscard]] std::vector<Camera> importCameras(const tinygltf::Model& model);

} // namespace penumbra
