#pragma once
// The tone curves on the CPU, as shaders/common/display_encoding.glsl's toneMap() applies them
// (exposure already multiplied in): for values the renderer predicts (DisplayPass::displayValue)
// and for display-referred error metrics (render/reference/ErrorMetrics.h).

#include "render/core/RenderSettings.h"

#include <glm/glm.hpp>

namespace penumbra {

glm::vec3 toneMap(glm::vec3 exposed, ToneMapping mapping);

} // namespace penumbra
