// The ranges the scene format allows for the integer render settings
// (docs/scene-format.md, "render" and "lights"): one table for the loader, which
// refuses a value outside, and for the window, whose keys stop at the ends.
#pragma once

#include "scene/Scene.h"

#include <algorithm>

namespace rt {

struct IntRange {
    int min;
    int max;
    constexpr int clamp(int value) const { return std::clamp(value, min, max); }
    constexpr bool contains(int value) const { return value >= min && value <= max; }
};

namespace renderRange {
constexpr IntRange maxDepth {0, limits::maxDepth};
constexpr IntRange queueSize {1, limits::maxQueueSize};
constexpr IntRange samplesPerPixel {1, limits::maxSamplesPerPixel};
constexpr IntRange lightSamples {1, limits::maxLightSamples};
} // namespace renderRange

} // namespace rt
