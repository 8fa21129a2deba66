#pragma once
// The render settings' Dear ImGui widgets, one per settings-schema entry of a panel section
// ("shadows", "motionBlur", "display"; SettingsPanelModel.h says which widget each gets).

#include "render/core/RenderSettings.h"

namespace penumbra {

// Draws the section's widgets into the current ImGui window, edits going straight into
// `settings`; returns how many it drew.
int settingsWidgets(const char* section, RenderSettings& settings);

} // namespace penumbra
