#include "ProgressBar.h"

#include <unistd.h>

#include <string>

namespace penumbra {

ProgressBar::ProgressBar(int total, bool enabled, int lineEvery)
    : mTotal(total), mEnabled(enabled), mTerminal(isatty(STDERR_FILENO) != 0),
      mLineEvery(lineEvery > 0 ? lineEvery : 10), mStart(std::chrono::steady_clock::now()) {}

double ProgressBar::secondsPerFrame() const {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - mStart).count();
    return mDone > 0 ? elapsed / mDone : 0.0;
}

void ProgressBar::frameDone(int frameNumber) {
    ++mDone;
    if (!mEnabled)
        return;
    const double perFrame = secondsPerFrame();
    const double eta = perFrame * (mTotal - mDone);
    if (mTerminal) {
        constexpr int kWidth = 30;
        const int filled = mTotal > 0 ? mDone * kWidth / mTotal : kWidth;
        std::fprintf(stderr, "\r[%s%s] %d/%d frames, %.2f s/frame, ETA %.0f s   ",
                     std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(kWidth - filled), '.').c_str(), mDone, mTotal, perFrame,
                     eta);
    } else if (mDone % mLineEvery == 0 || mDone == mTotal) {
        std::fprintf(stderr, "frame %d (%d/%d), %.2f s/frame, ETA %.0f s\n", frameNumber, mDone,
                     mTotal, perFrame, eta);
    }
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (mEnabled && mTerminal)
        std::fprintf(stderr, "\n");
}

} // namespace penumbra
