#pragma once
// Every knob of the renderer in one struct, with the defaults the programs start from. The range
// each accepts, its flag, suite key and help are in the settings schema
// (render/core/SettingsSchema.h), which validate() checks. docs/rendering.md explains what each
// one does and how the defaults were measured.

#include "scenegraph/PhongMapping.h"

#include <glm/glm.hpp>

#include <map>
#include <string>
#include <vector>

namespace penumbra {

// How the main pass filters the shadow-map comparison (percentage-closer filtering).
enum class PcfMode {
    Hardware2x2, // one bilinear hardware-compared tap: 2x2 texels
    Grid4,       // 2x2 nearest taps, offsets -0.5..0.5 texels
    Grid16,      // 4x4 nearest taps, offsets -1.5..1.5 texels
    Grid64,      // 8x8 nearest taps, offsets -3.5..3.5 texels (the source's PCF)
    Poisson,     // 16 bilinear taps on a Poisson disk, rotated per pixel
    Nearest,     // one nearest hardware-compared tap: hard shadows, the cheapest lookup
};

// Where the motion-blur pass takes its per-pixel velocity from.
enum class VelocitySource {
    Object,  // the main pass's velocity target: per-node and camera motion (exact)
    Camera,  // the source's reconstruction from depth and the camera matrices (eq. 3.0-3.3):
             // camera motion only, objects moving on their own are not blurred
    Shutter, // per-node and camera motion between the shutter's open and close times, from the
             // animation curves and camera path (Renderer::render's ShutterMotion): exact for
             // the shutter interval, blurred over the whole velocity (no shutter scale)
};

enum class ToneMapping {
    Clamp,    // clamp(exposure * c, 0, 1): the fixed pipeline's behaviour (default)
    Reinhard, // c / (1 + c) on exposure * c, per channel
    Aces,     // Narkowicz's ACES filmic fit on exposure * c
};

// The main pass's depth buffer.
enum class DepthFormat {
    Fixed16, // GL_DEPTH_COMPONENT16
    Fixed24, // GL_DEPTH_COMPONENT24
    Float32, // GL_DEPTH_COMPONENT32F (default)
};

struct DepthSettings {
    DepthFormat format = DepthFormat::Float32;
    // Reversed-Z: clip depth 0..1 (glClipControl), near -> 1 and far (or infinity) -> 0, depth
    // cleared to 0 and tested with GL_GREATER. With a float buffer the float exponent then
    // cancels the perspective 1/z, so precision is nearly constant in relative depth.
    bool reversedZ = true;
};

struct ShadowSettings {
    bool enabled = true;
    int mapSize = 1024;               // texels per side, 1..8192 (cube maps: per face)
    std::vector<int> mapSizePerLight; // indexed by LightId; 0 or missing: mapSize
    PcfMode pcf = PcfMode::Grid16;
    // The source's constant offset: the compared depth moves this fraction of the shadow
    // frustum's depth range (far - near) towards the light. For directional lights (orthographic
    // maps) that is exactly a depth-buffer unit; for spot and point lights it is applied to the
    // linear distance, so it has the same world size near and far. The source used 0.005;
    // range 0..0.1.
    float constantBias = 0.0005f;
    // glPolygonOffset(slopeBias, slopeBiasUnits) while rendering the maps: depth grows with the
    // surface slope as seen from the light. Ranges 0..16 and 0..1024.
    float slopeBias = 1.5f;
    float slopeBiasUnits = 2.0f;
    // The receiver's position moves along its normal before the lookup by this many times the
    // filter's reach (hw and grid4: 1 texel, grid16: 2, grid64: 4, Poisson: radius + 1), in
    // world units of one shadow-map texel at that point. 0..8.
    float normalOffset = 1.0f;
    float poissonRadius = 2.5f; // texels, Poisson kernel radius, 0.5..16
    // Kernels larger than 2x2 (grid16, grid64, Poisson) first read their footprint's corners and
    // centre and run the full kernel only where those disagree: the same value in fully lit
    // and fully shadowed regions. docs/performance.md has the measured speed and error.
    bool adaptivePcf = true;
    // Directional lights: maps per light, 1..4 (render/core/ShadowCascades.h). 1 is one map
    // fitted to the whole view; more cut the view depth into slices, each with its own map of
    // mapSize, so near shadows get small texels. Only the first casting directional light of a
    // frame is cascaded. cascadeSplitLambda blends the slices' ends from uniform (0) to
    // logarithmic (1) in view depth. docs/rendering.md has the measured accuracy.
    int cascades = 1;
    float cascadeSplitLambda = 0.75f;
    // At most this many point lights get a cube map per frame, those nearest the camera among
    // the ones that light something visible (ShadowPass.h has the policy); 0..128.
    int maxPointShadows = 16;

    int mapSizeFor(size_t lightIndex) const {
        if (lightIndex < mapSizePerLight.size() && mapSizePerLight[lightIndex] > 0)
            return mapSizePerLight[lightIndex];
        return mapSize;
    }
};

struct MotionBlurSettings {
    bool enabled = true;
    int samples = 12;           // taps along the velocity, 1..64
    float shutter = 0.5f;       // fraction of the frame interval the shutter is open, 0..1
    float maxBlurPixels = 32.f; // the blur vector's length is clamped to this, 0..512
    VelocitySource source = VelocitySource::Object;
    // Taps per pixel of blur length: a pixel takes clamp(ceil(length * tapsPerPixel) + 1, 2,
    // samples) taps, so short blurs cost few. 0: always `samples` taps. 0 or 0.25..16.
    float tapsPerPixel = 1.0f;
    // Side of the screen tiles (pixels) classified by their longest blur: tiles where nothing
    // moves by half a pixel are not blurred. 0: off; 4..256. Object and shutter velocities
    // while the camera stands still (a moving camera moves every tile at once, and the camera
    // mode's velocities are the camera's).
    int tileSize = 16;
    // Gather the blur inside the display pass, straight into the 8-bit display target: one
    // full-screen pass and one HDR target write fewer. Renderer::readHdr() then needs
    // RenderSettings::keepHdr (the same draw also writes the blurred HDR colour). Off: always a
    // pass of its own. The same image either way, up to the 16-bit float rounding of the blurred
    // colour the separate pass stores.
    bool fuseWithDisplay = true;
    // Bilinear taps along the blur (smooth at any spacing). Off: each tap reads the nearest
    // texel, a quarter of the texture reads (the cheaper choice on a software rasteriser), for
    // about 0.3 dB less PSNR against the accumulated reference on the bundled scene.
    bool bilinearTaps = true;
};

struct RenderSettings {
    int width = 1280;         // 1..16384
    int height = 720;         // 1..16384
    glm::vec3 ambient{0.03f}; // scene ambient a_scene (GL_LIGHT_MODEL_AMBIENT), linear
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f}; // background, linear
    SpotFalloff spotFalloff = SpotFalloff::Smooth;
    ToneMapping toneMapping = ToneMapping::Clamp;
    float exposure = 1.0f; // multiplies the HDR colour before tone mapping, 0..1e6
    DepthSettings depth;
    ShadowSettings shadows;
    MotionBlurSettings motionBlur;
    bool gpuTimers = true; // GPU timer queries per pass
    // A scene without lights gets one directional light (3 lux, white, casting shadows) shining
    // from above the camera's left shoulder, fixed to the camera, as glTF viewers do.
    bool defaultLight = true;
    // Anisotropic filtering of mipmapped, linearly magnified textures: at most this many samples
    // per lookup along a pixel's footprint (1..16; 1: plain trilinear, as three.js and Filament
    // default to). Sharper textures on surfaces seen at grazing angles; on llvmpipe each sample
    // is a trilinear lookup of its own, so 8 can double a textured frame's cost
    // (docs/performance.md).
    int textureAnisotropy = 8;
    // Skip work that cannot change the image: shadow maps of lights that light nothing visible,
    // re-renders of maps whose light and casters did not move, the blur pass when no pixel
    // moves (docs/rendering.md, "Work skipping"). Off: every pass runs every frame, giving the
    // same image bit for bit (tests and the benchmark compare the two).
    bool skipUnneededWork = true;
    // Debug output for the shadow references (docs/references.md): the main pass also writes
    // lights 0..3's shadow factors (1 lit, 0 shadowed, -1 no geometry) into a float target,
    // read with Renderer::readShadowFactors(). Off: no extra target, no extra shader output.
    bool shadowFactorOutput = false;
    // Keep the frame's HDR images for Renderer::readHdr(), readUnblurredHdr() and
    // readVelocity(): the HDR colour and velocity targets also when nothing blurs, and the
    // blurred HDR colour when the blur is gathered inside the display pass (that draw writes it
    // as a second colour output; the display image does not change). Off: a frame that does not
    // blur (motion blur off, or nothing moved) and has no blended draws renders straight into
    // the 8-bit display target with tone mapping at the end of the main pass, without the HDR
    // targets and the display pass; the image is the same up to the HDR target's 16-bit
    // rounding (1 level at most). A fused blur keeps no blurred HDR colour.
    bool keepHdr = false;
    // View-frustum culling: the main pass skips primitives whose world bounds lie outside the
    // camera's clip volume (they still cast shadows). The same image either way.
    bool frustumCulling = true;
    // Clustered light lists: with at least this many ranged point and spot lights (and a
    // perspective camera) each fragment loops only over the lights whose range reaches its
    // screen tile and depth slice (LightClusters.h: 16 x 9 tiles x 48 slices), plus the
    // directional and unranged lights. 0: never. The same terms in the same order as the full
    // loop, so the same image (docs/rendering.md). 0..65536.
    int clusteredLightThreshold = 16;

    // Empty when every value is in the schema's range, else e.g.
    // "shadows.mapSize = 0 is outside 1..8192".
    [[nodiscard]] std::string validate() const;
};

// The names of the choices, as command lines, suite files, the viewer and logs spell them:
// one table per enum, so every front end accepts the same words.
const std::map<std::string, PcfMode>& pcfModeNames(); // hw grid4 grid16 grid64 poisson
const std::map<std::string, VelocitySource>& velocitySourceNames(); // object camera shutter
const std::map<std::string, ToneMapping>& toneMappingNames();       // clamp reinhard aces
const std::map<std::string, DepthFormat>& depthFormatNames();       // 16 24 32f
const std::map<std::string, SpotFalloff>& spotFalloffNames();       // smooth linear

const char* toString(PcfMode mode);
const char* toString(VelocitySource source);
const char* toString(ToneMapping mapping);
const char* toString(DepthFormat format);
const char* toString(SpotFalloff falloff);

} // namespace penumbra
