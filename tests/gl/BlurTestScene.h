#pragma once
// The motion-blur tests' scene and frame: a grey box in front of a dark blue wall, seen from +Z
// and lit by one directional light, and both images of one rendered frame.

#include "render/Renderer.h"
#include "scenegraph/Scene.h"

namespace penumbra::test {

struct BlurScene {
    Scene scene;
    NodeId box, camera;
};

// Box (half size 0.5) at the origin, wall (6x6) at z = -2 facing the camera at z = 5
// (yfov 0.8, near 0.5, far 30). Not yet updated: the tests set the motion.
BlurScene makeBlurScene();

struct BlurFrame {
    RgbaImage8 display;
    RgbaImageF hdr;
};

// Renders `s` from its camera and reads the display, then the HDR colour (after a frame whose
// blur went into the display pass, readHdr() needs settings.keepHdr).
BlurFrame renderBlurFrame(Renderer& renderer, const BlurScene& s, const RenderSettings& settings);

} // namespace penumbra::test
