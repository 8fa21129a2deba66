#include "SettingsWidgets.h"

#include "SettingsPanelModel.h"

#include <imgui.h>

#include <algorithm>
#include <array>

namespace penumbra {

namespace {

// One render setting, its widget chosen by the schema entry's kind (SettingsPanelModel); false
// for the per-light sizes, which the Lights section draws.
bool settingWidget(const PanelControl& control, RenderSettings& settings) {
    const Setting& setting = *control.setting;
    const char* label = setting.label.c_str();
    const ImGuiSliderFlags flags = control.logarithmic ? ImGuiSliderFlags_Logarithmic : 0;
    switch (control.widget) {
    case PanelWidget::Checkbox: {
        bool on = panelNumber(control, settings) != 0.0;
        if (ImGui::Checkbox(label, &on))
            setPanelNumber(control, settings, on ? 1.0 : 0.0);
        break;
    }
    case PanelWidget::SliderInt: {
        int value = int(panelNumber(control, settings));
        if (ImGui::SliderInt(label, &value, int(control.sliderMin), int(control.sliderMax), "%d",
                             flags))
            setPanelNumber(control, settings, value);
        break;
    }
    case PanelWidget::SliderFloat: {
        float value = float(panelNumber(control, settings));
        if (ImGui::SliderFloat(label, &value, float(control.sliderMin), float(control.sliderMax),
                               "%.4g", flags))
            setPanelNumber(control, settings, value);
        break;
    }
    case PanelWidget::Combo: {
        int index = panelComboIndex(control, settings);
        std::array<const char*, 16> items{};
        const size_t count = std::min(control.items.size(), items.size());
        for (size_t i = 0; i < count; ++i)
            items[i] = control.items[i].c_str();
        if (ImGui::Combo(label, &index, items.data(), int(count)))
            setPanelComboIndex(control, settings, index);
        break;
    }
    case PanelWidget::ColourEdit: {
        glm::vec3 colour = setting.getColour(settings);
        if (ImGui::ColorEdit3(label, &colour.x, ImGuiColorEditFlags_Float))
            setting.setColour(settings, setting.nonNegative ? glm::max(colour, 0.0f) : colour);
        break;
    }
    case PanelWidget::PerLightSize: // drawn per light in the Lights section
        return false;
    }
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s\n%s (%s)", setting.help.c_str(), setting.key.c_str(),
                          setting.allowed().c_str());
    return true;
}

} // namespace

int settingsWidgets(const char* section, RenderSettings& settings) {
    int drawn = 0;
    for (const PanelControl& control : settingsPanelControls())
        if (control.setting->section() == section)
            drawn += settingWidget(control, settings) ? 1 : 0;
    return drawn;
}

} // namespace penumbra
