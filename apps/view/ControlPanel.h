#pragma once
// The Dear ImGui control panel: scene info and file opening, camera, animation, every render
// setting, per-light switches, screenshots and a live per-pass GPU timing graph. It edits
// ViewerState in place and returns what ViewerApp has to act on.

#include "TimingHistory.h"
#include "ViewerState.h"

#include <string>

namespace penumbra {

struct PanelActions {
    bool frame = false;            // frame the scene bounds with the viewer camera
    bool reset = false;            // back to the start-up camera and time
    bool cut = false;              // camera or time jumped: start a new motion history
    bool animationChanged = false; // state.animation is another set of clips
    bool screenshot = false;       // write one of state.screenshotKind
    bool vsyncChanged = false;
    bool reloadShaders = false; // rebuild the renderer (re-reads every shader file)
    bool addKeyframe = false;   // record the current view
    bool clearRecording = false;
    bool playRecording = false;  // switch to the recorded path
    bool saveRecording = false;  // to state.recordPath
    std::string open;            // a file to load, empty: none
    bool variantChanged = false; // state.variantChoice is a new material variant
};

class ControlPanel {
public:
    static constexpr float kWidth = 250.0f; // pixels; the panel sits at the window's left edge

    PanelActions draw(ViewerState& state, const TimingHistory& timings);
    // The newest error in a small box, for when the panel is hidden.
    void drawErrorOverlay(const ViewerState& state);
    // While a file loads: its name, stage and a progress bar, with or without the panel.
    void drawLoadingOverlay(const ViewerState& state);
};

} // namespace penumbra
