// The time of a moving scene in the window (docs/ray-window.md, "Moving scenes"):
// scene time moves on with wall time while running and stands still while paused
// (Space, as in bounce_demo). The physics is exact for any step (motion/BallPhysics),
// so the window's frame rate changes how often the ball is drawn, never where it is.
//
// Pure: the window measures wall time and hands it in, so tests drive it by hand.
#pragma once

namespace rt {

class AnimationClock {
public:
    // wallSeconds (>= 0) of wall time passed: scene time moves on by as much, unless paused.
    void advance(double wallSeconds);

    void setPaused(bool paused) { m_paused = paused; }
    void togglePause() { m_paused = !m_paused; }
    bool isPaused() const { return m_paused; }

    // Jumps to a scene time (>= 0; a negative one counts as 0), paused or not.
    void setTime(double seconds);
    double time() const { return m_time; }

private:
    double m_time = 0.0;
    bool m_paused = false;
};

} // namespace rt
