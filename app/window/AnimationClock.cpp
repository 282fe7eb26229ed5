#include "window/AnimationClock.h"

#include <algorithm>

namespace rt {

void AnimationClock::advance(double wallSeconds)
{
    if (!m_paused)
        m_time += std::max(0.0, wallSeconds);
}

void AnimationClock::setTime(double seconds)
{
    m_time = std::max(0.0, seconds);
}

} // namespace rt
