#pragma once
// One peer case rendered as scripts/compare-threejs.sh renders it (PeerScene.h's set-up, 320x180)
// and compared with its committed three.js picture, for the GL tests that hold models to the
// target (PeerComparisonGLTest, ReferenceImagesGLTest).

#include "PeerTargets.h"

#include "render/core/PeerComparison.h"

#include <optional>
#include <string>

namespace penumbra::test {

// Loads `c`'s model from PENUMBRA_SAMPLE_ASSETS, renders it with the harness's set-up at 320x180
// and compares it with tests/data/threejs/<model>.png on the model's pixels. Nullopt with `error`
// when the model or the picture does not load.
std::optional<PeerFigures> compareWithThreeJs(const PeerCase& c, std::string& error);

} // namespace penumbra::test
