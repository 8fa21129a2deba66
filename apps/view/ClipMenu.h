#pragma once
// The Animation section's clip menu: "all clips", "none (rest pose)" and each of the scene's
// clips, each with the AnimationSelection it stands for. GL- and ImGui-free, so the viewer's
// parts test checks the entries.

#include "scenegraph/AnimationSelection.h"

#include <span>
#include <string>
#include <vector>

namespace penumbra {

struct ClipMenuEntry {
    std::string label;
    AnimationSelection selection;
};

std::vector<ClipMenuEntry> clipMenuEntries(std::span<const Animation> animations);

// What the closed menu shows for `selection`: an entry's label, or for several clips (from
// --animation 0,2) their indices, "clips 0, 2".
std::string clipMenuPreview(const AnimationSelection& selection,
                            std::span<const ClipMenuEntry> entries);

} // namespace penumbra
