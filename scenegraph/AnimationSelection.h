#pragma once
// Which of a scene's animation clips play, named the same way by penumbra-render --animation, a
// suite case's "animation" field and the viewer's menu (docs/animation.md):
//
//     "all"      every clip, in file order (the default)
//     "none"     no clip: the nodes' own transforms (the rest pose)
//     "0,Walk"   the listed clips, by index or by name, applied in that order
//
// Where two playing clips animate the same channel, the later one wins. An entry made only of
// digits is an index (a clip named "2" is reached by its own index).
//
//     std::string error;
//     std::optional<AnimationSelection> chosen = parseAnimationSelection("Walk", scene.animations,
//     error); if (chosen) applyAnimationSelection(scene, *chosen); // before scene.update(t)

#include "Animation.h"
#include "Ids.h"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace penumbra {

class Scene;

struct AnimationSelection {
    bool all = true;                // every clip in file order; `clips` unused
    std::vector<AnimationId> clips; // when !all: these, in this order (empty: none)

    bool operator==(const AnimationSelection&) const = default;
};

// The selection `text` names among `animations`; nullopt with `error` (which lists the clips
// there are) when an entry names no clip. The error does not name the option: callers prefix
// "--animation" or the suite's case.
[[nodiscard]] std::optional<AnimationSelection>
parseAnimationSelection(std::string_view text, std::span<const Animation> animations,
                        std::string& error);

// Scene::restoreRestPose(), then Scene::playAllAnimations() or setPlayingAnimations(clips): the
// next update() poses the scene as if these clips had always been the only ones playing.
void applyAnimationSelection(Scene& scene, const AnimationSelection& selection);

// The end time (seconds) of the longest playing clip: what a clock loops over. 0: none.
double playingAnimationsEnd(const Scene& scene);

// "1: Walk, 0.7083 s" (index, name or "(unnamed)", duration with 4 significant digits): one clip
// as penumbra-info, the errors and the viewer's menu show it.
std::string clipLabel(std::span<const Animation> animations, size_t index);

// "0: Survey, 3.417 s; 1: Walk, 0.7083 s; ..." or "none".
std::string clipList(std::span<const Animation> animations);

} // namespace penumbra
