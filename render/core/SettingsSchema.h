#pragma once
// The one table of render settings: per RenderSettings member its key, command-line flag, suite
// JSON key, range or choices, default and help. The front ends are made from it: the CLI options
// of penumbra-render and penumbra-view (apps/common/SettingsOptions.h), the scene-test suite's
// "settings" parser (render/sequence/SceneTestSuite.cpp), the viewer's panel
// (apps/view/SettingsPanelModel.h), RenderSettings::validate() and the table in
// docs/rendering.md (penumbra-render --settings-markdown; a CTest compares the two).
//
// Adding a setting is one entry in settingsSchema() (SettingsSchema.cpp), e.g.
//
//     integer("shadows.mapSize", "--shadow-size", "shadowSize", "map size", {1, 8192},
//             "shadow map resolution per light (cube maps: per face)",
//             [](RenderSettings& s) -> int& { return s.shadows.mapSize; }),
//
// then `penumbra-render --settings-markdown` pasted into docs/rendering.md's settings section.
// A flag (bool) entry names the switch that turns its default off ("--no-shadows"); an entry
// without a CLI flag, JSON key or panel label ("") is left out of that front end.

#include "render/core/RenderSettings.h"

#include <functional>
#include <string>
#include <vector>

namespace penumbra {

enum class SettingKind {
    Flag,          // bool
    Integer,       // int, with a range
    Real,          // float, with a range
    Choice,        // an enum, one of `choices`
    Colour,        // glm::vec3 (or a vec4's rgb, alpha 1): r g b, or one grey value
    PerLightSizes, // std::vector<int> indexed by glTF light: LIGHT=SIZE (0: the global size)
};

struct SettingRange {
    double min = 0.0;
    double max = 0.0;
    bool zeroIsOff = false;   // 0 is accepted too and means "off"
    bool logarithmic = false; // the panel's slider (wide ranges)
    // The panel slider's span when narrower than the range (typing, ctrl+click, goes further).
    double sliderMin = 0.0, sliderMax = 0.0;
};

struct SettingChoice {
    std::string name; // as every front end spells it (RenderSettings.h's name tables)
    int value;        // the enum's value
};

struct Setting {
    std::string key;     // the member's path, "shadows.mapSize": messages, docs, lookups
    std::string cliFlag; // "--shadow-size"; a Flag's switch ("--no-shadows"); "": none
    std::string jsonKey; // the suite file's "settings" field, "shadowSize"; "": none
    std::string label;   // the viewer panel's widget label; "": not in the panel
    std::string help;    // one line
    SettingKind kind = SettingKind::Flag;
    SettingRange range;                 // Integer, Real, PerLightSizes (each size)
    std::vector<SettingChoice> choices; // Choice, in the enum's order
    bool greyAllowed = false;           // Colour: one value means r = g = b
    bool nonNegative = false;           // Colour: components >= 0

    // Flag, Integer, Real and Choice (the enum's value) read and written as a number.
    std::function<double(const RenderSettings&)> get;
    std::function<void(RenderSettings&, double)> set;
    std::function<glm::vec3(const RenderSettings&)> getColour;
    std::function<void(RenderSettings&, glm::vec3)> setColour;
    std::function<std::vector<int>&(RenderSettings&)> perLightSizes;

    // Where the panel shows it: the key's group ("shadows", "motionBlur"), else "display".
    std::string section() const;
    // "" when `value` is allowed, else "shadows.mapSize = 0 is outside 1..8192".
    [[nodiscard]] std::string rangeError(double value) const;
    // The choice's name for an enum value; nullptr when there is none.
    const char* choiceName(int value) const;
    // The enum value for a name (exact spelling); false when there is none.
    [[nodiscard]] bool choiceValue(const std::string& name, int& value) const;
    // The value in `settings` as the docs and messages show it: "on", "1024", "grid16",
    // "0.03 0.03 0.03", "none".
    std::string shown(const RenderSettings& settings) const;
    // The range or choices as the docs show them: "1..8192", "0 or 4..256", "hw grid4 ...".
    std::string allowed() const;
};

// Every setting, in the docs' order (validate() reports the first entry out of range).
const std::vector<Setting>& settingsSchema();

// The entry with this key; nullptr when there is none.
const Setting* findSetting(const std::string& key);

// "" or the first value out of range (RenderSettings::validate() returns this).
[[nodiscard]] std::string validateSettings(const RenderSettings& settings);

// "" or why the per-light sizes do not fit a scene with `lightCount` glTF lights, e.g.
// "shadows.mapSizePerLight: light 9 but the scene has 2 lights (0..1)".
[[nodiscard]] std::string checkLightIndices(const RenderSettings& settings, size_t lightCount);

// The docs table: key, default, range or choices, CLI flag, suite key, help.
std::string settingsMarkdownTable();

// A number as messages and docs show it (6 significant digits: 0.0005, 1e+06).
std::string formatSettingNumber(double value);

} // namespace penumbra
