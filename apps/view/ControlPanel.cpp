#include "ControlPanel.h"

#include "SettingsPanelModel.h"
#include "SettingsWidgets.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace penumbra {

namespace {

// ImGui::Combo over an enum whose values are 0..N-1 in the order of `names`.
template <typename Enum, size_t N>
bool enumCombo(const char* label, Enum& value, const std::array<const char*, N>& names) {
    int index = int(value);
    if (!ImGui::Combo(label, &index, names.data(), int(N)))
        return false;
    value = Enum(index);
    return true;
}

// A light's shadow-map size: "default" (0, the global map size) or a power of two in the schema's
// range.
bool lightMapSizeCombo(const char* label, int& size) {
    static constexpr std::array<int, 7> kSizes{128, 256, 512, 1024, 2048, 4096, 8192};
    static const double kLargest = findSetting("shadows.mapSizePerLight")->range.max;
    char preview[16];
    std::snprintf(preview, sizeof preview, size > 0 ? "%d" : "default", size);
    bool changed = false;
    if (ImGui::BeginCombo(label, preview)) {
        if (ImGui::Selectable("default", size <= 0))
            size = 0, changed = true;
        for (int candidate : kSizes) {
            if (candidate > kLargest)
                break;
            char text[16];
            std::snprintf(text, sizeof text, "%d", candidate);
            if (ImGui::Selectable(text, size == candidate))
                size = candidate, changed = true;
        }
        ImGui::EndCombo();
    }
    return changed;
}

void timingGraph(const TimingHistory& timings, TimingSeries series, const char* name) {
    char overlay[48];
    std::snprintf(overlay, sizeof overlay, "%s %.2f ms", name, timings.latest(series));
    ImGui::PlotLines("##timing", timings.values(series), timings.count(series),
                     timings.offset(series), overlay, 0.0f, timings.scale(series),
                     ImVec2(ImGui::GetContentRegionAvail().x, 36.0f)); // 1.86: no -1 "fill"
}

void sceneSection(ViewerState& state, PanelActions& actions) {
    if (!ImGui::CollapsingHeader("Scene", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    ImGui::TextWrapped("%s", std::filesystem::path(state.scenePath).filename().c_str());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s", state.scenePath.c_str());
    const SceneSummary& s = state.summary;
    ImGui::Text("nodes %zu, triangles %zu", s.activeNodes, s.triangles);
    ImGui::Text("lights %zu, cameras %zu", s.lights, s.cameras);
    ImGui::Text("animations %zu (%.2f s)", s.animations, s.animationDuration);
    ImGui::Text("draws %zu, shadow maps %zu", state.stats.drawCount, state.stats.shadowMaps);
    if (state.stats.droppedShadowLights)
        ImGui::Text("%zu casters without a shadow map", state.stats.droppedShadowLights);
    ImGui::SetNextItemWidth(-60.0f);
    const bool entered =
        ImGui::InputText("##open", &state.openPath, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("Open") || entered) && !state.openPath.empty())
        actions.open = state.openPath;
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("or drop a .gltf/.glb (scene) or .json (camera path) on the window");
    ImGui::PopStyleColor();
}

// KHR_materials_variants: the file's material variants, shown only for a file that has them.
void variantSection(ViewerState& state, PanelActions& actions) {
    if (state.variantNames.empty() ||
        !ImGui::CollapsingHeader("Material variant", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    const char* preview = state.variantChoice < 0
                              ? "file materials"
                              : state.variantNames[size_t(state.variantChoice)].c_str();
    if (ImGui::BeginCombo("variant", preview)) {
        if (ImGui::Selectable("file materials", state.variantChoice < 0))
            state.variantChoice = -1, actions.variantChanged = true;
        for (int i = 0; i < int(state.variantNames.size()); ++i)
            if (ImGui::Selectable(state.variantNames[size_t(i)].c_str(), state.variantChoice == i))
                state.variantChoice = i, actions.variantChanged = true;
        ImGui::EndCombo();
    }
}

void cameraSection(ViewerState& state, PanelActions& actions) {
    if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    const std::string pathLabel = "path: " + state.cameraPathName;
    const char* preview = state.cameraChoice == kPathCamera ? pathLabel.c_str()
                          : state.cameraChoice < 0          ? "viewer (orbit/fly)"
                                                   : state.cameraNames[state.cameraChoice].c_str();
    if (ImGui::BeginCombo("camera", preview)) {
        if (ImGui::Selectable("viewer (orbit/fly)", state.cameraChoice == kViewerCamera))
            state.cameraChoice = kViewerCamera, actions.cut = true;
        if (!state.cameraPathName.empty() &&
            ImGui::Selectable(pathLabel.c_str(), state.cameraChoice == kPathCamera))
            state.cameraChoice = kPathCamera, actions.cut = true;
        for (int i = 0; i < int(state.cameraNames.size()); ++i)
            if (ImGui::Selectable(state.cameraNames[i].c_str(), state.cameraChoice == i))
                state.cameraChoice = i, actions.cut = true;
        ImGui::EndCombo();
    }
    int mode = int(state.camera.mode());
    ImGui::RadioButton("orbit", &mode, int(CameraMode::Orbit));
    ImGui::SameLine();
    ImGui::RadioButton("fly (Tab)", &mode, int(CameraMode::Fly));
    state.camera.setMode(CameraMode(mode));
    float fovDegrees = float(glm::degrees(state.camera.yfov()));
    if (ImGui::SliderFloat("fov", &fovDegrees, 10.0f, 120.0f, "%.0f deg"))
        state.camera.setYfov(glm::radians(double(fovDegrees)));
    float flySpeed = float(state.camera.flySpeed());
    if (ImGui::SliderFloat("fly speed", &flySpeed, 0.05f, 5.0f, "%.2f radii/s",
                           ImGuiSliderFlags_Logarithmic))
        state.camera.setFlySpeed(flySpeed);
    actions.frame |= ImGui::Button("Frame (F)");
    ImGui::SameLine();
    actions.reset |= ImGui::Button("Reset (R)");
}

void recordSection(ViewerState& state, PanelActions& actions) {
    if (!ImGui::CollapsingHeader("Record path"))
        return;
    ImGui::Text("%zu keyframes", state.recordedKeys);
    actions.addKeyframe |= ImGui::Button("Add (K)");
    ImGui::SameLine();
    actions.playRecording |= ImGui::Button("Play");
    ImGui::SameLine();
    actions.clearRecording |= ImGui::Button("Clear");
    ImGui::InputText("file", &state.recordPath);
    actions.saveRecording |= ImGui::Button("Save");
}

void animationSection(ViewerState& state, PanelActions& actions) {
    if (!ImGui::CollapsingHeader("Animation", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    AnimationClock& clock = state.clock;
    const std::string preview = clipMenuPreview(state.animation, state.clips);
    if (ImGui::BeginCombo("clips", preview.c_str())) {
        for (const ClipMenuEntry& entry : state.clips)
            if (ImGui::Selectable(entry.label.c_str(), entry.selection == state.animation) &&
                entry.selection != state.animation) {
                state.animation = entry.selection;
                actions.animationChanged = true;
            }
        ImGui::EndCombo();
    }
    if (ImGui::Button(clock.playing() ? "Pause (Space)" : "Play (Space)"))
        clock.setPlaying(!clock.playing());
    ImGui::SameLine();
    ImGui::Text("%.3f s", clock.time());
    float speed = float(clock.speed());
    if (ImGui::SliderFloat("speed", &speed, -4.0f, 4.0f, "%.2fx"))
        clock.setSpeed(speed);
    float time = float(clock.time());
    const float end = float(std::max(clock.duration(), 1.0));
    if (ImGui::SliderFloat("time", &time, 0.0f, end, "%.3f s")) {
        clock.setTime(time);
        actions.cut = true; // a scrub is a jump, not motion
    }
}

void shadowSection(ViewerState& state) {
    if (!ImGui::CollapsingHeader(panelSectionTitle("shadows")))
        return;
    settingsWidgets("shadows", state.settings);
}

void motionBlurSection(ViewerState& state) {
    if (!ImGui::CollapsingHeader(panelSectionTitle("motionBlur")))
        return;
    settingsWidgets("motionBlur", state.settings);
}

void displaySection(ViewerState& state, PanelActions& actions) {
    if (!ImGui::CollapsingHeader(panelSectionTitle("display")))
        return;
    settingsWidgets("display", state.settings);
    actions.vsyncChanged |= ImGui::Checkbox("vsync", &state.vsync);
    actions.reloadShaders |= ImGui::Button("Reload shaders");
}

void lightSection(ViewerState& state) {
    if (!ImGui::CollapsingHeader("Lights"))
        return;
    if (state.lights.empty())
        ImGui::TextDisabled("no lights (the default light is used)");
    std::vector<int>& sizes = state.settings.shadows.mapSizePerLight;
    for (size_t i = 0; i < state.lights.size(); ++i) {
        ImGui::PushID(int(i));
        ImGui::TextUnformatted(state.lightNames[i].c_str());
        ImGui::Checkbox("on", &state.lights[i].enabled);
        ImGui::SameLine();
        ImGui::Checkbox("casts shadows", &state.lights[i].castsShadows);
        if (sizes.size() <= i)
            sizes.resize(i + 1, 0);
        lightMapSizeCombo("shadow map", sizes[i]);
        ImGui::PopID();
    }
}

void screenshotSection(ViewerState& state, PanelActions& actions) {
    if (!ImGui::CollapsingHeader("Screenshot"))
        return;
    enumCombo("kind", state.screenshotKind,
              std::array{"PNG (rendered)", "EXR (linear HDR)", "PNG (window + panel)"});
    ImGui::InputText("folder", &state.screenshotFolder);
    actions.screenshot |= ImGui::Button("Save (F12)");
}

void timingSection(ViewerState& state, const TimingHistory& timings) {
    if (!ImGui::CollapsingHeader("GPU timings", ImGuiTreeNodeFlags_DefaultOpen))
        return;
    ImGui::Text("frame %.1f ms (%.1f fps)", state.frameMilliseconds,
                state.frameMilliseconds > 0.0f ? 1000.0f / state.frameMilliseconds : 0.0f);
    if (!state.settings.gpuTimers)
        ImGui::TextDisabled("GPU timers are off (Display)");
    ImGui::PushID("frame");
    timingGraph(timings, TimingSeries::Frame, "frame");
    ImGui::PopID();
    ImGui::PushID("shadow");
    timingGraph(timings, TimingSeries::Shadow, "shadow");
    ImGui::PopID();
    ImGui::PushID("main");
    timingGraph(timings, TimingSeries::Main, "main");
    ImGui::PopID();
    ImGui::PushID("blur");
    timingGraph(timings, TimingSeries::MotionBlur, "blur + display");
    ImGui::PopID();
}

void messageSection(const ViewerState& state) {
    for (const ViewerMessage& message : state.messages) {
        if (message.error)
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
        ImGui::TextWrapped("%s", message.text.c_str());
        if (message.error)
            ImGui::PopStyleColor();
    }
    if (!state.messages.empty())
        ImGui::Separator();
}

} // namespace

PanelActions ControlPanel::draw(ViewerState& state, const TimingHistory& timings) {
    PanelActions actions;
    const ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(0.0f, 0.0f), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kWidth, io.DisplaySize.y), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    if (ImGui::Begin("Penumbra (H hides)")) {
        ImGui::PushItemWidth(-110.0f);
        messageSection(state);
        sceneSection(state, actions);
        timingSection(state, timings);
        variantSection(state, actions);
        cameraSection(state, actions);
        animationSection(state, actions);
        recordSection(state, actions);
        shadowSection(state);
        motionBlurSection(state);
        displaySection(state, actions);
        lightSection(state);
        screenshotSection(state, actions);
        ImGui::PopItemWidth();
    }
    ImGui::End();
    return actions;
}

void ControlPanel::drawErrorOverlay(const ViewerState& state) {
    const ViewerMessage* newest = nullptr;
    for (const ViewerMessage& message : state.messages)
        if (message.error)
            newest = &message;
    if (!newest)
        return;
    ImGui::SetNextWindowPos(ImVec2(8.0f, 8.0f), ImGuiCond_Always);
    ImGui::SetNextWindowBgAlpha(0.75f);
    ImGui::Begin("##error", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs);
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.4f, 0.35f, 1.0f));
    ImGui::TextUnformatted(newest->text.c_str());
    ImGui::PopStyleColor();
    ImGui::End();
}

void ControlPanel::drawLoadingOverlay(const ViewerState& state) {
    const ViewerState::Loading& loading = state.loading;
    if (!loading.active)
        return;
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(viewport->WorkPos.x + viewport->WorkSize.x * 0.5f,
                                   viewport->WorkPos.y + viewport->WorkSize.y * 0.5f),
                            ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(0.8f);
    ImGui::Begin("##loading", nullptr,
                 ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                     ImGuiWindowFlags_NoInputs);
    ImGui::Text("Loading %s (%.1f s)", loading.file.c_str(), loading.seconds);
    char label[64];
    if (loading.total > 0) {
        std::snprintf(label, sizeof label, "%s %u/%u", loading.stage.c_str(), loading.done,
                      loading.total);
        ImGui::ProgressBar(float(loading.done) / float(loading.total), ImVec2(260.0f, 0.0f), label);
    } else { // a stage without a count: a bar that sweeps, so the window is seen to be alive
        std::snprintf(label, sizeof label, "%s", loading.stage.c_str());
        ImGui::ProgressBar(float(std::fmod(ImGui::GetTime() * 0.5, 1.0)), ImVec2(260.0f, 0.0f),
                           label);
    }
    ImGui::End();
}

} // namespace penumbra
