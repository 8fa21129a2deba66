#pragma once
// Measurements shared by the numerical-stability GL tests (docs/stability.md): non-finite
// pixels, image differences and settings for small, plain renders.

#include "render/core/RenderSettings.h"
#include "render/image/Image.h"
#include "scenegraph/Material.h"

#include <glm/glm.hpp>

namespace penumbra::test {

// KHR_materials_unlit in `color`: the pixel shows exactly that colour, whatever the lights.
Material unlitMaterial(const glm::vec3& color);

// Shadows, motion blur and the default light off, ambient 0, the given size.
RenderSettings plainSettings(int width, int height);

// NaN or infinite values among all channels.
size_t countNonFinite(const RgbaImageF& image);
// Largest |a - b| over R, G and B (ImageDifference.h; the test fails when the sizes differ).
float maxAbsDifference(const RgbaImageF& a, const RgbaImageF& b);
// Largest distance of a pixel of b (rgb, per channel) outside the range of a's values in its 3x3
// neighbourhood: 0 when b is a with its edges shifted by at most one pixel (a value between two
// neighbours is what a sub-pixel shift of an edge or a soft ramp gives).
float maxDifferenceWithinOnePixel(const RgbaImageF& a, const RgbaImageF& b);
// Largest value of channel c.
float maxChannel(const RgbaImageF& image, int c);

} // namespace penumbra::test
