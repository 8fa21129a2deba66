#include "render/FrameTimer.h"

namespace penumbra {

void FrameTimer::begin(const char* pass) {
    if (!mEnabled)
        return;
    const size_t index = mPending.size() * 2;
    while (mQueries.size() <= index + 1)
        mQueries.push_back(GlQuery::create(GL_TIMESTAMP));
    mPending.push_back({pass, index});
    glQueryCounter(mQueries[index].id(), GL_TIMESTAMP);
    // llvmpipe resolves a timestamp while it rasterises the batch ("scene") it was recorded in,
    // once per screen tile, keeping the last. A begin stamp in the same batch as the pass's
    // draws therefore reads close to the pass's end: a frame drawn straight to the display,
    // whose framebuffer equals the previous frame's (no switch, so no implicit flush), timed
    // its 1280x720 main pass as 0.001-5 ms. Flushing right after the stamp resolves it before
    // the pass starts. Only while timing; on a real GPU a flush costs next to nothing.
    glFlush();
}

void FrameTimer::end() {
    if (mEnabled && !mPending.empty())
        glQueryCounter(mQueries[mPending.back().query + 1].id(), GL_TIMESTAMP);
}

PassTimes FrameTimer::collect() {
    PassTimes times;
    for (const Pending& pending : mPending) {
        GLuint64 start = 0, end = 0;
        glGetQueryObjectui64v(mQueries[pending.query].id(), GL_QUERY_RESULT, &start);
        glGetQueryObjectui64v(mQueries[pending.query + 1].id(), GL_QUERY_RESULT, &end);
        times.push({pending.pass, end > start ? double(end - start) * 1e-6 : 0.0});
    }
    mPending.clear();
    return times;
}

} // namespace penumbra
