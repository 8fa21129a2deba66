#include "render/core/RenderPresets.h"

namespace penumbra {

const std::map<std::string, Preset>& presetNames() {
    static const std::map<std::string, Preset> names{
        {"fast", Preset::Fast}, {"balanced", Preset::Balanced}, {"accurate", Preset::Accurate}};
    return names;
}

const char* toString(Preset preset) {
    switch (preset) {
    case Preset::Fast:
        return "fast";
    case Preset::Balanced:
        return "balanced";
    case Preset::Accurate:
        return "accurate";
    }
    return "?";
}

namespace {

// What a preset sets.
struct PresetKnobs {
    int mapSize;
    PcfMode pcf;
    int blurSamples;
    bool bilinearTaps;
    float blurTapsPerPixel;
};

// Shadows: measured on the bundled scene at 1280x720 (docs/benchmark.md, "Presets"): against
// ray-cast hard shadows the one-tap lookups are both the cheapest and the least misclassified
// filters (nearest more so, the bilinear hw tap smoother to look at).
// Blur: chosen on the motion scene (`penumbra-bench --scenes motion --sections blur`), where
// the pan blurs 84% of the pixels by 23 pixels on average; the bundled scene's short blurs do
// not tell the knobs apart. Nearest-texel taps stop at 37.4 dB even with 32 samples (their
// positions snap to texels); bilinear ones reach 38.4 dB with 6 samples and 39.0 dB with 16
// under the defaults' soft shadows. `fast` keeps 4 nearest taps (35.3 dB, 4.3 texel reads per
// pixel: the cheapest point of the front); `accurate` 16 bilinear (39.0 dB: 24 or 32 samples
// add 0.05 dB for 40-60% more reads).
// `balanced` (`--sections balanced`, docs/benchmark.md): what bounds its PSNR on the motion
// scene is the hardness of its shadow edges, not the blur: the gather moves a shadow with the
// surface it falls on, and the casters' shadows there spin, run and slide; the harder the
// edge, the larger that error. Hard 1024 shadows stop at 37.5 dB even with 32 blur samples,
// and the map size (512-2048) and bias barely move it. A wider edge does: one bilinear tap on
// a 512 map (an edge as wide as two 1024 texels, the cost of one tap, a quarter of the shadow
// pass's texels) with 8 bilinear samples is the cheapest setting measured at 38 dB (38.06;
// 7 samples 37.98, 6 samples 37.85). On the bundled scene's short blurs the cap of 8 taps
// seldom binds (0.5 taps per pixel of blur).
// Held out: on a second long-motion scene none of this was chosen on (`--scenes motion-heldout`,
// tests/benchmark/CheckHeldOutMotion.cmake) fast scores 32.20, balanced 34.74, accurate 34.43 dB:
// balanced misses 38 there, as does every blur knob (32 samples: 35.15 dB; the silhouettes of
// what moves against the pan bound it), while the knobs' order and knees hold.
PresetKnobs knobsOf(Preset preset) {
    switch (preset) {
    case Preset::Fast:
        return {512, PcfMode::Nearest, 4, false, 0.5f};
    case Preset::Balanced:
        return {512, PcfMode::Hardware2x2, 8, true, 0.5f};
    case Preset::Accurate:
        return {4096, PcfMode::Hardware2x2, 16, true, 1.0f};
    }
    return knobsOf(Preset::Balanced);
}

} // namespace

RenderSettings withPreset(RenderSettings base, Preset preset) {
    const PresetKnobs knobs = knobsOf(preset);
    base.shadows.mapSize = knobs.mapSize;
    base.shadows.pcf = knobs.pcf;
    base.motionBlur.samples = knobs.blurSamples;
    base.motionBlur.bilinearTaps = knobs.bilinearTaps;
    base.motionBlur.tapsPerPixel = knobs.blurTapsPerPixel;
    return base;
}

} // namespace penumbra
