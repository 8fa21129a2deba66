#pragma once
// Progress of a frame sequence on stderr. On a terminal: one line redrawn in place with a bar,
// frames done, seconds per frame and the ETA. Elsewhere (CI logs, job schedulers): a plain line
// every `lineEvery` frames and at the end, so logs stay short and greppable.

#include <chrono>
#include <cstdio>

namespace penumbra {

class ProgressBar {
public:
    ProgressBar(int total, bool enabled, int lineEvery = 10);
    void frameDone(int frameNumber);
    void finish();
    double secondsPerFrame() const;

private:
    int mTotal;
    int mDone = 0;
    bool mEnabled;
    bool mTerminal;
    int mLineEvery;
    std::chrono::steady_clock::time_point mStart;
};

} // namespace penumbra
