// FrameRateMeter: frames per second as a window shows it on screen, from the times its
// frames were painted: the frames of the last second (a window that paints slowly is
// counted over its last two frames, so the number never waits a whole second).
#pragma once

#include <deque>

namespace rt {

class FrameRateMeter {
public:
    // The span the rate is averaged over.
    static constexpr double windowSeconds = 1.0;

    // A frame painted at `seconds` (any clock that only goes forward).
    void addFrame(double seconds);
    // Frames per second over the frames of the last windowSeconds; 0 before two frames.
    double framesPerSecond() const;
    void reset() { m_times.clear(); }

private:
    std::deque<double> m_times;
};

} // namespace rt
