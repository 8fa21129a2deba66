#pragma once
// The scene time the viewer shows: play/pause, speed, scrubbing and looping over the file's
// animations. Kept in double so hours of playback add no drift to the frame interval; the
// glTF animations and a camera-path node evaluated at time() stay in step because they read
// the same clock.

namespace penumbra {

class AnimationClock {
public:
    // Longest animation end time, seconds; 0: nothing to loop over (time still advances).
    void setDuration(double seconds) { mDuration = seconds; }
    double duration() const { return mDuration; }

    double time() const { return mTime; }
    void setTime(double seconds) { mTime = seconds; }
    bool playing() const { return mPlaying; }
    void setPlaying(bool playing) { mPlaying = playing; }
    double speed() const { return mSpeed; }
    void setSpeed(double speed) { mSpeed = speed; }

    // Moves time on by `wallSeconds` x speed when playing; returns true when it wrapped around
    // the end (or start, when playing backwards): a jump the caller treats as a cut.
    bool advance(double wallSeconds);

private:
    double mDuration = 0.0;
    double mTime = 0.0;
    double mSpeed = 1.0;
    bool mPlaying = true;
};

} // namespace penumbra
