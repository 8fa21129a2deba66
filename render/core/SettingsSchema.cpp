#include "render/core/SettingsSchema.h"

#include <algorithm>
#include <sstream>
#include <type_traits>

namespace penumbra {

namespace {

// Each entry's accessor is one captureless lambda returning a reference to the member, so an
// entry names its member once. `get` calls it on a const RenderSettings through const_cast and
// only reads the result (reading a const object that way is well defined).

Setting flag(std::string key, std::string cliSwitch, std::string jsonKey, std::string label,
             std::string help, bool& (*field)(RenderSettings&)) {
    Setting s;
    s.key = std::move(key), s.cliFlag = std::move(cliSwitch), s.jsonKey = std::move(jsonKey);
    s.label = std::move(label), s.help = std::move(help), s.kind = SettingKind::Flag;
    s.get = [field](const RenderSettings& r) {
        return double(field(const_cast<RenderSettings&>(r)));
    };
    s.set = [field](RenderSettings& r, double v) { field(r) = v != 0.0; };
    return s;
}

Setting integer(std::string key, std::string cliFlag, std::string jsonKey, std::string label,
                SettingRange range, std::string help, int& (*field)(RenderSettings&)) {
    Setting s;
    s.key = std::move(key), s.cliFlag = std::move(cliFlag), s.jsonKey = std::move(jsonKey);
    s.label = std::move(label), s.help = std::move(help), s.kind = SettingKind::Integer;
    s.range = range;
    s.get = [field](const RenderSettings& r) {
        return double(field(const_cast<RenderSettings&>(r)));
    };
    s.set = [field](RenderSettings& r, double v) { field(r) = int(v); };
    return s;
}

Setting real(std::string key, std::string cliFlag, std::string jsonKey, std::string label,
             SettingRange range, std::string help, float& (*field)(RenderSettings&)) {
    Setting s;
    s.key = std::move(key), s.cliFlag = std::move(cliFlag), s.jsonKey = std::move(jsonKey);
    s.label = std::move(label), s.help = std::move(help), s.kind = SettingKind::Real;
    s.range = range;
    s.get = [field](const RenderSettings& r) {
        return double(field(const_cast<RenderSettings&>(r)));
    };
    s.set = [field](RenderSettings& r, double v) { field(r) = float(v); };
    return s;
}

template <typename Enum>
Setting choice(std::string key, std::string cliFlag, std::string jsonKey, std::string label,
               const std::map<std::string, Enum>& names, std::string help,
               std::type_identity_t<Enum& (*)(RenderSettings&)> field) {
    Setting s;
    s.key = std::move(key), s.cliFlag = std::move(cliFlag), s.jsonKey = std::move(jsonKey);
    s.label = std::move(label), s.help = std::move(help), s.kind = SettingKind::Choice;
    for (const auto& [name, value] : names)
        s.choices.push_back({name, int(value)});
    std::sort(s.choices.begin(), s.choices.end(),
              [](const SettingChoice& a, const SettingChoice& b) { return a.value < b.value; });
    s.get = [field](const RenderSettings& r) {
        return double(int(field(const_cast<RenderSettings&>(r))));
    };
    s.set = [field](RenderSettings& r, double v) { field(r) = Enum(int(v)); };
    return s;
}

// `rgb` reads and writes the colour's first three components (a vec4 keeps its alpha).
Setting colour(std::string key, std::string cliFlag, std::string jsonKey, std::string label,
               std::string help, bool greyAllowed, bool nonNegative,
               std::function<glm::vec3(const RenderSettings&)> get,
               std::function<void(RenderSettings&, glm::vec3)> set) {
    Setting s;
    s.key = std::move(key), s.cliFlag = std::move(cliFlag), s.jsonKey = std::move(jsonKey);
    s.label = std::move(label), s.help = std::move(help), s.kind = SettingKind::Colour;
    s.greyAllowed = greyAllowed, s.nonNegative = nonNegative;
    s.getColour = std::move(get), s.setColour = std::move(set);
    return s;
}

// A table, one entry per setting in the panel's order: long by design, since splitting it would
// scatter the one place that lists every setting.
std::vector<Setting> makeSchema() {
    using R = RenderSettings;
    std::vector<Setting> all = {
        integer("width", "--width", "width", "", {1, 16384}, "image width in pixels",
                [](R& s) -> int& { return s.width; }),
        integer("height", "--height", "height", "", {1, 16384}, "image height in pixels",
                [](R& s) -> int& { return s.height; }),
        colour(
            "ambient", "--ambient", "ambient", "ambient",
            "scene ambient colour a_scene (linear r g b, or one grey value)", true, true,
            [](const R& s) { return s.ambient; }, [](R& s, glm::vec3 c) { s.ambient = c; }),
        colour(
            "clearColor", "--background", "background", "background",
            "background colour (linear r g b)", false, false,
            [](const R& s) { return glm::vec3(s.clearColor); },
            [](R& s, glm::vec3 c) { s.clearColor = glm::vec4(c, 1.0f); }),
        choice<SpotFalloff>(
            "spotFalloff", "--spot-falloff", "spotFalloff", "spot falloff", spotFalloffNames(),
            "spot cone edge: smooth (KHR_lights_punctual t^2) or linear (the source's ramp)",
            [](R& s) -> SpotFalloff& { return s.spotFalloff; }),
        integer("specularLobes", "--specular-lobes", "specularLobes", "specular lobes", {1, 2},
                "specular lobes per light: 1 the classic Phong lobe, 2 adds a lobe fitted to "
                "GGX's tail (smooth metals off the mirror direction)",
                [](R& s) -> int& { return s.specularLobes; }),
        choice<ToneMapping>("toneMapping", "--tonemap", "toneMapping", "tone map",
                            toneMappingNames(), "tone mapping after the exposure",
                            [](R& s) -> ToneMapping& { return s.toneMapping; }),
        real("exposure", "--exposure", "exposure", "exposure",
             {.min = 0, .max = 1e6, .logarithmic = true, .sliderMin = 0.01, .sliderMax = 100},
             "HDR multiplier before tone mapping", [](R& s) -> float& { return s.exposure; }),
        flag("defaultLight", "--no-default-light", "defaultLight", "default light",
             "a directional light for scenes without lights",
             [](R& s) -> bool& { return s.defaultLight; }),
        integer("textureAnisotropy", "--anisotropy", "anisotropy", "anisotropy", {1, 16},
                "most anisotropic samples per texture lookup (mipmapped, linear textures; 1: "
                "plain trilinear)",
                [](R& s) -> int& { return s.textureAnisotropy; }),
        choice<DepthFormat>("depth.format", "--depth", "depthFormat", "depth buffer",
                            depthFormatNames(), "the main pass's depth buffer",
                            [](R& s) -> DepthFormat& { return s.depth.format; }),
        flag("depth.reversedZ", "--no-reversed-z", "reversedZ", "reversed-Z",
             "reversed-Z depth, near -> 1 (off: standard GL depth, near -> 0)",
             [](R& s) -> bool& { return s.depth.reversedZ; }),
        flag("shadows.enabled", "--no-shadows", "shadows", "shadows", "shadow mapping",
             [](R& s) -> bool& { return s.shadows.enabled; }),
        integer("shadows.mapSize", "--shadow-size", "shadowSize", "map size",
                {.min = 1, .max = 8192, .logarithmic = true},
                "shadow map resolution per light (cube maps: per face)",
                [](R& s) -> int& { return s.shadows.mapSize; }),
        choice<PcfMode>("shadows.pcf", "--pcf", "pcf", "PCF", pcfModeNames(),
                        "shadow filter: nearest (1 tap), hw (2x2 hardware), grid4, grid16, "
                        "grid64 (the source's 8x8), poisson",
                        [](R& s) -> PcfMode& { return s.shadows.pcf; }),
        real("shadows.poissonRadius", "--poisson-radius", "poissonRadius", "poisson radius",
             {0.5, 16}, "Poisson kernel radius in texels",
             [](R& s) -> float& { return s.shadows.poissonRadius; }),
        real("shadows.constantBias", "--bias-constant", "biasConstant", "constant bias",
             {.min = 0, .max = 0.1, .logarithmic = true},
             "constant bias: fraction of the light frustum's depth range (the source used 0.005)",
             [](R& s) -> float& { return s.shadows.constantBias; }),
        real("shadows.slopeBias", "--bias-slope", "biasSlope", "slope bias", {0, 16},
             "glPolygonOffset factor", [](R& s) -> float& { return s.shadows.slopeBias; }),
        real("shadows.slopeBiasUnits", "--bias-units", "biasUnits", "slope units",
             {.min = 0, .max = 1024, .logarithmic = true}, "glPolygonOffset units",
             [](R& s) -> float& { return s.shadows.slopeBiasUnits; }),
        real("shadows.normalOffset", "--bias-normal", "biasNormal", "normal offset", {0, 8},
             "normal offset of the lookup, in texels times the PCF filter's reach",
             [](R& s) -> float& { return s.shadows.normalOffset; }),
        flag("shadows.adaptivePcf", "--no-adaptive-pcf", "adaptivePcf", "adaptive PCF",
             "PCF reads corners and centre first, the rest only where they disagree (off: "
             "every tap)",
             [](R& s) -> bool& { return s.shadows.adaptivePcf; }),
        integer("shadows.cascades", "--shadow-cascades", "shadowCascades", "cascades", {1, 4},
                "shadow maps of the first casting directional light, each for a slice of the "
                "view depth (1: one map fitted to the whole view)",
                [](R& s) -> int& { return s.shadows.cascades; }),
        real("shadows.cascadeSplitLambda", "--cascade-split-lambda", "cascadeSplitLambda",
             "split lambda", {0, 1},
             "cascade split blend: 0 uniform, 1 logarithmic in view depth (Zhang's practical "
             "splits)",
             [](R& s) -> float& { return s.shadows.cascadeSplitLambda; }),
        integer("shadows.maxPointShadows", "--max-point-shadows", "maxPointShadows",
                "point shadows", {0, 128},
                "most point lights with a shadow per frame, the nearest the camera first "
                "(past 4 they share one cube-map array)",
                [](R& s) -> int& { return s.shadows.maxPointShadows; }),
        flag("motionBlur.enabled", "--no-blur", "motionBlur", "motion blur", "motion blur",
             [](R& s) -> bool& { return s.motionBlur.enabled; }),
        integer("motionBlur.samples", "--blur-samples", "blurSamples", "samples", {1, 64},
                "motion-blur taps per pixel", [](R& s) -> int& { return s.motionBlur.samples; }),
        real("motionBlur.shutter", "--shutter", "shutter", "shutter", {0, 1},
             "fraction of the frame interval the shutter is open (blur length scale)",
             [](R& s) -> float& { return s.motionBlur.shutter; }),
        real("motionBlur.maxBlurPixels", "--max-blur", "maxBlur", "max blur", {0, 512},
             "longest blur in pixels", [](R& s) -> float& { return s.motionBlur.maxBlurPixels; }),
        choice<VelocitySource>(
            "motionBlur.source", "--velocity", "velocity", "velocity", velocitySourceNames(),
            "velocity source: object (per-node), camera (depth reconstruction) or shutter "
            "(animation curves and camera at the shutter's open and close)",
            [](R& s) -> VelocitySource& { return s.motionBlur.source; }),
        real("motionBlur.tapsPerPixel", "--blur-taps-per-pixel", "blurTapsPerPixel",
             "taps per pixel", {.min = 0.25, .max = 16, .zeroIsOff = true},
             "blur taps per pixel of blur length, at most the samples (0: always the samples)",
             [](R& s) -> float& { return s.motionBlur.tapsPerPixel; }),
        integer("motionBlur.tileSize", "--blur-tile", "blurTile", "blur tiles",
                {.min = 4, .max = 256, .zeroIsOff = true},
                "blur only screen tiles of this many pixels where something moves (0: off)",
                [](R& s) -> int& { return s.motionBlur.tileSize; }),
        flag("motionBlur.fuseWithDisplay", "--blur-separate", "blurInDisplay",
             "inside the display pass",
             "the blur inside the display pass (off: a pass of its own; same image)",
             [](R& s) -> bool& { return s.motionBlur.fuseWithDisplay; }),
        flag("motionBlur.bilinearTaps", "--blur-nearest-taps", "blurBilinearTaps", "bilinear taps",
             "bilinear blur taps (off: each tap reads the nearest texel)",
             [](R& s) -> bool& { return s.motionBlur.bilinearTaps; }),
        flag("skipUnneededWork", "--no-skip", "skipUnneededWork", "skip unneeded work",
             "skip work that cannot change the image (off: every pass every frame; same "
             "image)",
             [](R& s) -> bool& { return s.skipUnneededWork; }),
        flag("gpuTimers", "--no-gpu-timers", "gpuTimers", "GPU timers",
             "GPU timer queries per pass", [](R& s) -> bool& { return s.gpuTimers; }),
        // Debug output for the references: penumbra-render --reference turns it on itself.
        flag("shadowFactorOutput", "", "", "",
             "lights 0..3's shadow factors in a float target (set by --reference)",
             [](R& s) -> bool& { return s.shadowFactorOutput; }),
        // Culling and clustered light lists (docs/rendering.md). (RenderSettings::keepHdr is not
        // a setting of the image: the programs set it where they write HDR output.)
        flag("frustumCulling", "--no-culling", "frustumCulling", "frustum culling",
             "the main pass skips primitives outside the view frustum (same image)",
             [](R& s) -> bool& { return s.frustumCulling; }),
        integer("clusteredLightThreshold", "--cluster-threshold", "clusteredLightThreshold",
                "cluster threshold", {.min = 0, .max = 65536, .sliderMin = 0, .sliderMax = 256},
                "ranged point and spot lights from which the main pass uses clustered light "
                "lists (0: never)",
                [](R& s) -> int& { return s.clusteredLightThreshold; }),
    };
    Setting perLight;
    perLight.key = "shadows.mapSizePerLight";
    perLight.cliFlag = "--light-shadow-size";
    perLight.jsonKey = "lightShadowSize";
    perLight.label = "shadow map";
    perLight.help = "shadow map size for one light, LIGHT=SIZE with LIGHT the glTF light index "
                    "(repeatable; 0: the map size)";
    perLight.kind = SettingKind::PerLightSizes;
    perLight.range = {.min = 1, .max = 8192, .zeroIsOff = true, .logarithmic = true};
    perLight.perLightSizes = [](R& s) -> std::vector<int>& { return s.shadows.mapSizePerLight; };
    // Beside the global map size, as the docs list it.
    auto mapSize = std::find_if(all.begin(), all.end(),
                                [](const Setting& s) { return s.key == "shadows.mapSize"; });
    all.insert(mapSize + 1, std::move(perLight));
    return all;
}

} // namespace

const std::vector<Setting>& settingsSchema() {
    static const std::vector<Setting> schema = makeSchema();
    return schema;
}

const Setting* findSetting(const std::string& key) {
    for (const Setting& s : settingsSchema())
        if (s.key == key)
            return &s;
    return nullptr;
}

std::string formatSettingNumber(double value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

std::string Setting::section() const {
    const size_t dot = key.find('.');
    const std::string group = dot == std::string::npos ? "" : key.substr(0, dot);
    return group == "shadows" || group == "motionBlur" ? group : "display";
}

std::string Setting::rangeError(double value) const {
    if (kind != SettingKind::Integer && kind != SettingKind::Real &&
        kind != SettingKind::PerLightSizes)
        return {};
    // Real settings are floats: compared in float, 0.1f is inside 0..0.1.
    const bool inside = kind == SettingKind::Real
                            ? float(value) >= float(range.min) && float(value) <= float(range.max)
                            : value >= range.min && value <= range.max;
    if (inside || (range.zeroIsOff && value == 0.0))
        return {};
    return key + (kind == SettingKind::PerLightSizes ? "[i]" : "") + " = " +
           formatSettingNumber(value) + " is outside " + formatSettingNumber(range.min) + ".." +
           formatSettingNumber(range.max);
}

const char* Setting::choiceName(int value) const {
    for (const SettingChoice& c : choices)
        if (c.value == value)
            return c.name.c_str();
    return nullptr;
}

bool Setting::choiceValue(const std::string& name, int& value) const {
    for (const SettingChoice& c : choices)
        if (c.name == name) {
            value = c.value;
            return true;
        }
    return false;
}

std::string Setting::shown(const RenderSettings& settings) const {
    switch (kind) {
    case SettingKind::Flag:
        return get(settings) != 0.0 ? "on" : "off";
    case SettingKind::Integer:
    case SettingKind::Real:
        return formatSettingNumber(get(settings));
    case SettingKind::Choice: {
        const char* name = choiceName(int(get(settings)));
        return name ? name : "?";
    }
    case SettingKind::Colour: {
        const glm::vec3 c = getColour(settings);
        return formatSettingNumber(c.r) + " " + formatSettingNumber(c.g) + " " +
               formatSettingNumber(c.b);
    }
    case SettingKind::PerLightSizes: {
        std::string text;
        const std::vector<int>& sizes = perLightSizes(const_cast<RenderSettings&>(settings));
        for (size_t i = 0; i < sizes.size(); ++i)
            if (sizes[i] != 0)
                text +=
                    (text.empty() ? "" : " ") + std::to_string(i) + "=" + std::to_string(sizes[i]);
        return text.empty() ? "none" : text;
    }
    }
    return "?";
}

std::string Setting::allowed() const {
    switch (kind) {
    case SettingKind::Flag:
        return "on, off";
    case SettingKind::Integer:
    case SettingKind::Real:
        return (range.zeroIsOff ? "0 or " : "") + formatSettingNumber(range.min) + ".." +
               formatSettingNumber(range.max);
    case SettingKind::Choice: {
        std::string text;
        for (const SettingChoice& c : choices)
            text += (text.empty() ? "" : ", ") + c.name;
        return text;
    }
    case SettingKind::Colour:
        return std::string(greyAllowed ? "r g b or grey" : "r g b") + (nonNegative ? ", >= 0" : "");
    case SettingKind::PerLightSizes:
        return "LIGHT=SIZE, SIZE 0 (the map size) or " + formatSettingNumber(range.min) + ".." +
               formatSettingNumber(range.max);
    }
    return {};
}

std::string validateSettings(const RenderSettings& settings) {
    for (const Setting& s : settingsSchema()) {
        switch (s.kind) {
        case SettingKind::Integer:
        case SettingKind::Real:
            if (std::string error = s.rangeError(s.get(settings)); !error.empty())
                return error;
            break;
        case SettingKind::PerLightSizes:
            for (int size : s.perLightSizes(const_cast<RenderSettings&>(settings)))
                if (std::string error = s.rangeError(size); !error.empty())
                    return error;
            break;
        case SettingKind::Colour:
            if (const glm::vec3 c = s.getColour(settings);
                s.nonNegative && (c.r < 0 || c.g < 0 || c.b < 0))
                return s.key + " must not be negative";
            break;
        case SettingKind::Flag:
        case SettingKind::Choice:
            break;
        }
    }
    return {};
}

std::string checkLightIndices(const RenderSettings& settings, size_t lightCount) {
    const std::vector<int>& sizes = settings.shadows.mapSizePerLight;
    for (size_t i = lightCount; i < sizes.size(); ++i) {
        if (sizes[i] == 0)
            continue;
        return "shadows.mapSizePerLight: light " + std::to_string(i) + " but the scene has " +
               (lightCount == 0
                    ? std::string("no lights")
                    : std::to_string(lightCount) + " light" +
                          (lightCount == 1 ? " (0)"
                                           : "s (0.." + std::to_string(lightCount - 1) + ")"));
    }
    return {};
}

std::string settingsMarkdownTable() {
    const RenderSettings defaults;
    auto code = [](const std::string& text) { return text.empty() ? "" : "`" + text + "`"; };
    std::string table = "| Setting | Default | Range or choices | Flag | Suite key | What |\n"
                        "|---|---|---|---|---|---|\n";
    for (const Setting& s : settingsSchema())
        table += "| " + code(s.key) + " | " + s.shown(defaults) + " | " + s.allowed() + " | " +
                 code(s.cliFlag) + " | " + code(s.jsonKey) + " | " + s.help + " |\n";
    return table;
}

} // namespace penumbra
