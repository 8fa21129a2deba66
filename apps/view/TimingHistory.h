#pragma once
// The last N frames' timings per pass, for the panel's graphs: one ring buffer per series,
// read in order oldest to newest (ImGui::PlotLines with values_offset).

#include <algorithm>
#include <array>
#include <cstddef>
#include <iterator>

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
    // The buffer, how many values it holds and the index of the oldest (PlotLines' values,
    // values_count and values_offset).
    const float* values(TimingSeries series) const { return mRings[size_t(series)].values.data(); }
    int count(TimingSeries series) const { return int(mRings[size_t(series)].count); }
    int offset(TimingSeries series) const {
        const Ring& ring = mRings[size_t(series)];
        return ring.count < kFrames ? 0 : int(ring.next);
    }
    float latest(TimingSeries series) const {
        const Ring& ring = mRings[size_t(series)];
        return ring.count ? ring.values[(ring.next + kFrames - 1) % kFrames] : 0.0f;
    }
    // The graph's top: the 95th percentile plus a quarter, so one slow frame (shader
    // compilation, a scene upload) does not flatten the rest of the graph.
    float scale(TimingSeries series) const {
        const Ring& ring = mRings[size_t(series)];
        if (ring.count == 0)
            return 1.0f;
        std::array<float, kFrames> sorted = ring.values;
        const size_t n = ring.count;
        const size_t k = std::min(n - 1, n * 95 / 100);
        std::nth_element(sorted.begin(), sorted.begin() + ptrdiff_t(k),
                         sorted.begin() + ptrdiff_t(n));
        return std::max(sorted[k] * 1.25f, 0.01f);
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
