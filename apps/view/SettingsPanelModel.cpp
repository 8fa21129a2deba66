#include "SettingsPanelModel.h"

#include <algorithm>
#include <string>

namespace penumbra {

namespace {

PanelWidget widgetFor(SettingKind kind) {
    switch (kind) {
    case SettingKind::Flag:
        return PanelWidget::Checkbox;
    case SettingKind::Integer:
        return PanelWidget::SliderInt;
    case SettingKind::Real:
        return PanelWidget::SliderFloat;
    case SettingKind::Choice:
        return PanelWidget::Combo;
    case SettingKind::Colour:
        return PanelWidget::ColourEdit;
    case SettingKind::PerLightSizes:
        return PanelWidget::PerLightSize;
    }
    return PanelWidget::Checkbox;
}

std::vector<PanelControl> makeControls() {
    std::vector<PanelControl> controls;
    for (const Setting& s : settingsSchema()) {
        if (s.label.empty())
            continue;
        PanelControl c;
        c.setting = &s;
        c.widget = widgetFor(s.kind);
        const bool narrower = s.range.sliderMax > s.range.sliderMin;
        c.sliderMin = narrower ? s.range.sliderMin : s.range.zeroIsOff ? 0.0 : s.range.min;
        c.sliderMax = narrower ? s.range.sliderMax : s.range.max;
        c.logarithmic = s.range.logarithmic;
        for (const SettingChoice& choice : s.choices)
            c.items.push_back(choice.name);
        controls.push_back(std::move(c));
    }
    return controls;
}

} // namespace

const char* panelSectionTitle(const std::string& section) {
    if (section == "shadows")
        return "Shadows";
    if (section == "motionBlur")
        return "Motion blur";
    return "Display";
}

const std::vector<PanelControl>& settingsPanelControls() {
    static const std::vector<PanelControl> controls = makeControls();
    return controls;
}

double panelNumber(const PanelControl& control, const RenderSettings& settings) {
    return control.setting->get(settings);
}

void setPanelNumber(const PanelControl& control, RenderSettings& settings, double value) {
    const SettingRange& range = control.setting->range;
    if (range.zeroIsOff && value < range.min)
        value = value < range.min / 2 ? 0.0 : range.min;
    else
        value = std::clamp(value, range.min, range.max);
    control.setting->set(settings, value);
}

int panelComboIndex(const PanelControl& control, const RenderSettings& settings) {
    const int value = int(control.setting->get(settings));
    const std::vector<SettingChoice>& choices = control.setting->choices;
    for (size_t i = 0; i < choices.size(); ++i)
        if (choices[i].value == value)
            return int(i);
    return 0;
}

void setPanelComboIndex(const PanelControl& control, RenderSettings& settings, int index) {
    const std::vector<SettingChoice>& choices = control.setting->choices;
    if (index >= 0 && size_t(index) < choices.size())
        control.setting->set(settings, choices[size_t(index)].value);
}

} // namespace penumbra
