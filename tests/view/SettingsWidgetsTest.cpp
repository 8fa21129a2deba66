// The settings panel's widgets drawn for real: a Dear ImGui frame without a backend (ImGui builds
// its draw lists on the CPU), every section open. ImGui's own assertions catch a misused widget.

#include "SettingsWidgets.h"
#include "SettingsPanelModel.h"

#include <imgui.h>

#include <doctest/doctest.h>

using namespace penumbra;

TEST_CASE("the settings widgets draw every schema entry of the panel in a headless ImGui frame") {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(400.0f, 1200.0f);
    io.IniFilename = nullptr; // nothing written next to the test
    unsigned char* pixels = nullptr;
    int width = 0, height = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);

    RenderSettings settings;
    int drawn = 0;
    for (int frame = 0; frame < 2; ++frame) { // the second frame lays out what the first sized
        ImGui::NewFrame();
        ImGui::Begin("settings");
        drawn = 0;
        for (const char* section : kPanelSections)
            drawn += settingsWidgets(section, settings);
        ImGui::End();
        ImGui::Render();
    }
    // Every entry with a panel label but the per-light sizes (the Lights section draws those).
    int expected = 0;
    for (const Setting& s : settingsSchema())
        expected += !s.label.empty() && s.kind != SettingKind::PerLightSizes ? 1 : 0;
    CHECK(drawn == expected);
    // 39 entries less width, height, shadowFactorOutput and the per-light sizes.
    CHECK(expected == 35);
    CHECK(ImGui::GetDrawData()->TotalVtxCount > 0);
    CHECK(settings.validate() == ""); // drawing edits nothing
    ImGui::DestroyContext();
}
