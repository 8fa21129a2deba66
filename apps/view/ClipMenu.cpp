#include "ClipMenu.h"

#include <algorithm>

namespace penumbra {

std::vector<ClipMenuEntry> clipMenuEntries(std::span<const Animation> animations) {
    std::vector<ClipMenuEntry> entries{{"all clips", AnimationSelection{}},
                                       {"none (rest pose)", AnimationSelection{false, {}}}};
    for (size_t i = 0; i < animations.size(); ++i)
        entries.push_back({clipLabel(animations, i), AnimationSelection{false, {AnimationId{i}}}});
    return entries;
}

std::string clipMenuPreview(const AnimationSelection& selection,
                            std::span<const ClipMenuEntry> entries) {
    const auto found = std::find_if(entries.begin(), entries.end(), [&](const ClipMenuEntry& e) {
        return e.selection == selection;
    });
    if (found != entries.end())
        return found->label;
    std::string clips;
    for (AnimationId id : selection.clips)
        clips += (clips.empty() ? "" : ", ") + std::to_string(id.value);
    return "clips " + clips;
}

} // namespace penumbra
