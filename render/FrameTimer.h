#pragma once
// GPU time per pass from GL timer queries. begin()/end() bracket a pass with two GL_TIMESTAMP
// queries (glQueryCounter); collect() waits for this frame's results (the headless renderer
// reads them right away, so the stall is the price of exact per-frame numbers).
// Why timestamps rather than GL_TIME_ELAPSED: Mesa 22.3's llvmpipe returned 1.37e6 ms for a
// GL_TIME_ELAPSED query around the first frame's main pass, while timestamp pairs stay exact;
// the difference of two timestamps is the same elapsed GPU time on drivers that get both right.
// Nothing here allocates once the queries exist: pass names are string literals and a frame's
// times are a fixed-capacity list.

#include "render/gl/GlHandle.h"

#include <array>
#include <cstddef>
#include <vector>

namespace penumbra {

struct PassTime {
    const char* pass = ""; // a string literal: "shadow", "main", "motion-blur", "display"
    double milliseconds = 0.0;
};

// The passes of one frame in order, at most kCapacity (further ones are not recorded).
class PassTimes {
public:
    static constexpr size_t kCapacity = 16;
    void push(const PassTime& time) {
        if (mSize < kCapacity)
            mTimes[mSize++] = time;
    }
    size_t size() const { return mSize; }
    bool empty() const { return mSize == 0; }
    const PassTime& operator[](size_t i) const { return mTimes[i]; }
    const PassTime* begin() const { return mTimes.data(); }
    const PassTime* end() const { return mTimes.data() + mSize; }

private:
    std::array<PassTime, kCapacity> mTimes{};
    size_t mSize = 0;
};

class FrameTimer {
public:
    void setEnabled(bool enabled) { mEnabled = enabled; }
    // `pass` must outlive the frame (a string literal).
    void begin(const char* pass);
    void end();
    // The frame's times in begin() order; resets for the next frame.
    PassTimes collect();

private:
    struct Pending {
        const char* pass;
        size_t query;
    };
    bool mEnabled = true;
    std::vector<GlQuery> mQueries; // reused between frames
    std::vector<Pending> mPending; // cleared, not freed, each frame
};

} // namespace penumbra
