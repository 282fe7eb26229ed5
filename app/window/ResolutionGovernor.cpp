#include "window/ResolutionGovernor.h"

#include <algorithm>
#include <cmath>

namespace rt {

namespace {

// Weight of the newest frame in the running cost estimate: follows a change in
// cost within a few frames and smooths one frame's jitter.
constexpr double newFrameWeight = 0.5;

} // namespace

ResolutionGovernor::ResolutionGovernor(double budgetMs, double minScale)
    : m_budgetMs(budgetMs)
    , m_minScale(minScale)
{
}

void ResolutionGovernor::addFrame(double milliseconds, double scale)
{
    if (!(milliseconds > 0.0) || !(scale > 0.0))
        return;
    const double fullFrame = milliseconds / (scale * scale);
    m_fullFrameMs = m_fullFrameMs > 0.0 ? m_fullFrameMs + newFrameWeight * (fullFrame - m_fullFrameMs) : fullFrame;
}

void ResolutionGovernor::reset()
{
    m_fullFrameMs = 0.0;
}

double ResolutionGovernor::scale() const
{
    if (m_fullFrameMs <= 0.0)
        return 1.0;
    const double fitting = std::sqrt(m_budgetMs / m_fullFrameMs);
    const double stepped = std::floor(fitting / scaleStep) * scaleStep;
    return std::clamp(stepped, m_minScale, 1.0);
}

} // namespace rt
