// Timing frames: the one clock and median the command line and the benchmark share.
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace rt {

using FrameClock = std::chrono::steady_clock;

inline double millisecondsSince(FrameClock::time_point start)
{
    return std::chrono::duration<double, std::milli>(FrameClock::now() - start).count();
}

// The median; 0 for no values.
inline double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

} // namespace rt
