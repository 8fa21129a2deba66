#pragma once
// GPU time per pass from GL timer queries. begin()/end() bracket a pass with two GL_TIMESTAMP
// queries (glQueryCounter); collect() waits for this frame's results (the headless renderer
// reads them right away, so the stall is the price of exact per-frame numbers).
// Why timestamps rather than GL_TIME_ELAPSED: Mesa 22.3's llvmpipe returned 1.37e6 ms for a
// GL_TIME_ELAPSED query around the first frame's main pass, while timestamp pairs stay exact;
// the difference of two timestamps is the same elapsed GPU time on drivers that get both right.

#include "render/gl/GlHandle.h"

#include <string>
#include <vector>

namespace penumbra {

struct PassTime {
    std::string pass;
    double milliseconds = 0.0;
};

class FrameTimer {
public:
    void setEnabled(bool enabled) { mEnabled = enabled; }
    void begin(const char* pass);
    void end();
    // The frame's times in begin() order; resets for the next frame.
    std::vector<PassTime> collect();

private:
    struct Pending {
        std::string pass;
        size_t query;
    };
    bool mEnabled = true;
    std::vector<GlQuery> mQueries; // reused between frames
    std::vector<Pending> mPending;
};

} // namespace penumbra
