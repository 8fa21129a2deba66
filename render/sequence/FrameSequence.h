#pragma once
// Frames of a sequence: frame f is at time start + f / fps (computed from f alone, so a frame
// has the same time whether it is rendered in a full run or in a sub-range), its file name comes
// from a printf pattern with one integer field ("frames/frame_%05d.png").
//
//     FrameSequence sequence{.start = 0.0, .fps = 30.0, .count = 360};
//     std::optional<FrameRange> range = parseFrameRange("100:199", sequence.count, error);
//     std::string name = frameFileName("out/f_%04d.png", 100); // "out/f_0100.png"

#include <optional>
#include <string>

namespace penumbra {

struct FrameRange {
    int first = 0;
    int last = 0; // inclusive
    int count() const { return last - first + 1; }
};

struct FrameSequence {
    double start = 0.0;
    double fps = 30.0;
    int count = 1;

    double timeOf(int frame) const { return start + double(frame) / fps; }
    double frameInterval() const { return 1.0 / fps; }
    FrameRange all() const { return {0, count - 1}; }
};

// Frames covering `duration` seconds: a clamped path includes its end (duration * fps + 1
// frames), a loop stops one frame short of it (the end is the start again).
int framesFor(double duration, double fps, bool loops);

// "A:B" (inclusive), "A:" (to the end), ":B", or "A"; checked against 0..frameCount-1.
[[nodiscard]] std::optional<FrameRange> parseFrameRange(const std::string& text, int frameCount,
                                                        std::string& error);

// "" when the pattern has exactly one %d-style field (%d, %5d, %05d), else what is wrong.
[[nodiscard]] std::string checkFramePattern(const std::string& pattern);
std::string frameFileName(const std::string& pattern, int frame);

} // namespace penumbra
