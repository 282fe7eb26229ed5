#include "ui/FrameRateMeter.h"

namespace rt {

void FrameRateMeter::addFrame(double seconds)
{
    m_times.push_back(seconds);
    // Keep the frames of the window, and at least two to measure one interval.
    while (m_times.size() > 2 && seconds - m_times.front() > windowSeconds)
        m_times.pop_front();
}

double FrameRateMeter::framesPerSecond() const
{
    if (m_times.size() < 2)
        return 0.0;
    const double span = m_times.back() - m_times.front();
    return span > 0.0 ? static_cast<double>(m_times.size() - 1) / span : 0.0;
}

} // namespace rt
