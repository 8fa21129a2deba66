#pragma once
// What the control panel shows for the render settings, made from the settings schema
// (render/core/SettingsSchema.h): one control per schema entry with a panel label, its widget
// chosen by the entry's kind (checkbox, slider over the range, combo over the choices, colour),
// and the edits a widget makes written back through the schema. No ImGui here, so a unit test
// checks the panel's content (tests/view/ViewerPartsTest.cpp); ControlPanel.cpp draws it.

#include "render/core/SettingsSchema.h"

#include <string>
#include <vector>

namespace penumbra {

enum class PanelWidget {
    Checkbox,    // Flag
    SliderInt,   // Integer
    SliderFloat, // Real
    Combo,       // Choice
    ColourEdit,  // Colour
    PerLightSize // PerLightSizes: one size per light, drawn in the Lights section
};

struct PanelControl {
    const Setting* setting = nullptr;
    PanelWidget widget = PanelWidget::Checkbox;
    // The slider's span: the schema's range (from 0 where 0 means off), or its narrower
    // slider span (exposure 0.01..100 of 0..1e6).
    double sliderMin = 0.0, sliderMax = 0.0;
    bool logarithmic = false;
    std::vector<std::string> items; // Combo: the choices' names, in the enum's order
};

// The panel's sections, in the order it draws them.
inline constexpr const char* kPanelSections[] = {"shadows", "motionBlur", "display"};
const char* panelSectionTitle(const std::string& section); // "Shadows", "Motion blur", "Display"

// Every schema entry with a panel label, in schema order.
const std::vector<PanelControl>& settingsPanelControls();

// Reads and edits as the widgets make them.
double panelNumber(const PanelControl& control, const RenderSettings& settings);
// Stores a slider's value, moved into the schema's range: a value between 0 and the range's
// start snaps to the nearer of the two where 0 means off.
void setPanelNumber(const PanelControl& control, RenderSettings& settings, double value);
int panelComboIndex(const PanelControl& control, const RenderSettings& settings);
void setPanelComboIndex(const PanelControl& control, RenderSettings& settings, int index);

} // namespace penumbra
