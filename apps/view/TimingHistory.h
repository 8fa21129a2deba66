#pragma once
// The last N frames' timings per pass, for the panel's graphs: one ring buffer per series,
// read in order oldest to newest (ImGui::PlotLines with values_offset).

#include <algorithm>
#include <array>
#include <cstddef>

namespace penumbra {

enum class TimingSeries { Shadow, Main, MotionBlur, Display, Frame, Count };

class TimingHistory {
public:
    static constexpr size_t kFrames = 240;

    void push(TimingSeries series, float milliseconds) {
        Ring& ring = mRings[size_t(series)];
        ring.values[ring.next] = milliseconds;
        ring.next = (ring.next + 1) % kFrames;
        ring.count = std::min(ring.count + 1, kFrames);
    }
    // The buffer and the index of its oldest value (PlotLines' values and values_offset).
    const float* values(TimingSeries series) const { return mRings[size_t(series)].values.data(); }
    int offset(TimingSeries series) const { return int(mRings[size_t(series)].next); }
    float latest(TimingSeries series) const {
        const Ring& ring = mRings[size_t(series)];
        return ring.count ? ring.values[(ring.next + kFrames - 1) % kFrames] : 0.0f;
    }
    float maximum(TimingSeries series) const {
        const Ring& ring = mRings[size_t(series)];
        return *std::max_element(ring.values.begin(), ring.values.end());
    }

private:
    struct Ring {
        std::array<float, kFrames> values{};
        size_t next = 0;
        size_t count = 0;
    };
    std::array<Ring, size_t(TimingSeries::Count)> mRings;
};

} // namespace penumbra
