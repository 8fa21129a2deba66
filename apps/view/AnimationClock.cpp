#include "AnimationClock.h"

#include <cmath>

namespace penumbra {

bool AnimationClock::advance(double wallSeconds) {
    if (!mPlaying)
        return false;
    mTime += wallSeconds * mSpeed;
    if (mDuration <= 0.0 || (mTime >= 0.0 && mTime <= mDuration))
        return false;
    mTime = std::fmod(mTime, mDuration);
    if (mTime < 0.0)
        mTime += mDuration;
    return true;
}

} // namespace penumbra
