#include "views/ViewColours.h"

#include <glm/common.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rt {

namespace {

// The ramp's stops, evenly spaced over [0, 1].
constexpr std::array<glm::vec3, 5> heatStops {{
    {0.0f, 0.0f, 0.0f},
    {0.10f, 0.15f, 0.75f},
    {0.75f, 0.15f, 0.65f},
    {1.0f, 0.55f, 0.10f},
    {1.0f, 1.0f, 0.75f},
}};

// A colour per object number: hues a golden angle apart, so neighbours differ.
glm::vec3 objectColour(int object)
{
    const double hue = std::fmod(object * 0.6180339887498949, 1.0) * 6.0;
    const double x = 1.0 - std::abs(std::fmod(hue, 2.0) - 1.0);
    const std::array<glm::vec3, 6> sectors {{{1, x, 0}, {x, 1, 0}, {0, 1, x}, {0, x, 1}, {x, 0, 1}, {1, 0, x}}};
    return 0.25f + 0.75f * sectors[static_cast<std::size_t>(hue) % 6];
}

} // namespace

HeatmapTotals heatmapTotals(const Image &heatmapData)
{
    HeatmapTotals totals;
    for (int y = 0; y < heatmapData.height; ++y) {
        for (int x = 0; x < heatmapData.width; ++x) {
            const glm::vec3 rays = heatmapData.at(x, y);
            totals.queueRays += std::lround(rays.r);
            totals.shadowRays += std::lround(rays.g);
            totals.maxRaysPerPixel = std::max(totals.maxRaysPerPixel, static_cast<int>(std::lround(rays.b)));
        }
    }
    return totals;
}

glm::vec3 heatRamp(double x)
{
    const double scaled = std::clamp(x, 0.0, 1.0) * (heatStops.size() - 1);
    const auto stop = std::min(static_cast<std::size_t>(scaled), heatStops.size() - 2);
    return glm::mix(heatStops[stop], heatStops[stop + 1], static_cast<float>(scaled - stop));
}

double heatRampPosition(double rays, int maxRays)
{
    return maxRays > 0 ? std::log1p(std::max(rays, 0.0)) / std::log1p(maxRays) : 0.0;
}

Image colourView(FrameView view, const Image &data)
{
    if (view == FrameView::Shaded)
        return data;
    Image picture(data.width, data.height);
    // The frame's range, for the views whose colours scale with it.
    const HeatmapTotals totals = view == FrameView::Heatmap ? heatmapTotals(data) : HeatmapTotals {};
    float nearest = std::numeric_limits<float>::infinity(), farthest = 0.0f;
    for (std::size_t i = 0; view == FrameView::Depth && i < data.pixels.size(); i += 3) {
        if (data.pixels[i] > 0.0f) {
            nearest = std::min(nearest, data.pixels[i]);
            farthest = std::max(farthest, data.pixels[i]);
        }
    }
    for (int y = 0; y < data.height; ++y) {
        for (int x = 0; x < data.width; ++x) {
            const glm::vec3 value = data.at(x, y);
            glm::vec3 colour(0.0f);
            if (view == FrameView::Heatmap)
                colour = heatRamp(heatRampPosition(value.b, totals.maxRaysPerPixel));
            else if (view == FrameView::Normals && value != glm::vec3(0.0f))
                colour = 0.5f * value + 0.5f;
            else if (view == FrameView::Depth && value.r > 0.0f)
                colour
                    = glm::vec3(farthest > nearest ? 1.0f - 0.8f * (value.r - nearest) / (farthest - nearest) : 1.0f);
            else if (view == FrameView::ObjectId && value.r > 0.5f)
                colour = objectColour(static_cast<int>(std::lround(value.r)) - 1);
            picture.set(x, y, colour);
        }
    }
    return picture;
}

} // namespace rt
