#include "AnimationSelection.h"

#include "Scene.h"

#include <algorithm>
#include <cstdio>

namespace penumbra {

namespace {

bool allDigits(std::string_view text) {
    return !text.empty() &&
           std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::string available(std::span<const Animation> animations) {
    if (animations.empty())
        return "the scene has no animations";
    return "the scene's animations: " + clipList(animations) + "; or all, none";
}

// The clips one entry of the list names (a name may belong to several clips); empty: none.
std::vector<AnimationId> clipsNamed(std::string_view entry, std::span<const Animation> animations) {
    std::vector<AnimationId> found;
    if (allDigits(entry)) {
        // At most 9 digits so the value fits; longer is out of range anyway.
        if (entry.size() <= 9) {
            const size_t index = std::stoul(std::string(entry));
            if (index < animations.size())
                found.emplace_back(index);
        }
        return found;
    }
    for (size_t i = 0; i < animations.size(); ++i)
        if (animations[i].name == entry)
            found.emplace_back(i);
    return found;
}

} // namespace

std::optional<AnimationSelection> parseAnimationSelection(std::string_view text,
                                                          std::span<const Animation> animations,
                                                          std::string& error) {
    if (text == "all")
        return AnimationSelection{};
    if (text == "none")
        return AnimationSelection{false, {}};
    AnimationSelection selection{false, {}};
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        const std::string_view entry = text.substr(start, comma - start);
        if (entry.empty()) {
            error = "'" + std::string(text) + "': an empty entry in the list";
            return std::nullopt;
        }
        if (entry == "all" || entry == "none") {
            error = "'" + std::string(text) + "': '" + std::string(entry) +
                    "' stands alone, not in a list";
            return std::nullopt;
        }
        const std::vector<AnimationId> clips = clipsNamed(entry, animations);
        if (clips.empty()) {
            error = (allDigits(entry) ? "no animation number " : "no animation named ") +
                    ("'" + std::string(entry) + "' (") + available(animations) + ")";
            return std::nullopt;
        }
        // A clip listed twice plays once, at its first place.
        for (AnimationId id : clips)
            if (std::find(selection.clips.begin(), selection.clips.end(), id) ==
                selection.clips.end())
                selection.clips.push_back(id);
        start = comma + 1;
    }
    return selection;
}

void applyAnimationSelection(Scene& scene, const AnimationSelection& selection) {
    scene.restoreRestPose();
    if (selection.all)
        scene.playAllAnimations();
    else
        scene.setPlayingAnimations(selection.clips);
}

double playingAnimationsEnd(const Scene& scene) {
    double end = 0.0;
    scene.forEachPlayingAnimation([&](const Animation& a) { end = std::max(end, a.endTime()); });
    return end;
}

std::string clipLabel(std::span<const Animation> animations, size_t index) {
    const Animation& a = animations[index];
    char duration[32];
    std::snprintf(duration, sizeof duration, "%.4g s", a.duration());
    return std::to_string(index) + ": " + (a.name.empty() ? "(unnamed)" : a.name) + ", " + duration;
}

std::string clipList(std::span<const Animation> animations) {
    if (animations.empty())
        return "none";
    std::string list;
    for (size_t i = 0; i < animations.size(); ++i)
        list += (i ? "; " : "") + clipLabel(animations, i);
    return list;
}

} // namespace penumbra
