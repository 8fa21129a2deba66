#pragma once
// RenderSettings::defaultLight, the policy apart from the light table (LightTable.h): a frame
// whose scene has no light gets one directional light fixed to the camera, as glTF viewers
// do, so a model without lights is not black.

#include "render/core/CameraView.h"
#include "render/core/RenderSettings.h"

#include "scenegraph/PhongMapping.h"

#include <cstddef>
#include <optional>

namespace penumbra {

// The camera light (3 lux, white, casting shadows): its -Z axis along (0.4, -0.6, -1) in
// camera space, so it shines from above the camera's left shoulder (the camera's rotation
// only: it follows the camera's turns, not its position).
PhongLight cameraLight(const CameraView& camera);

// The light a frame adds to its `sceneLights` scene lights: the camera light when there are none
// and settings.defaultLight is on, else nothing.
std::optional<PhongLight> defaultLight(size_t sceneLights, const RenderSettings& settings,
                                       const CameraView& camera);

} // namespace penumbra
