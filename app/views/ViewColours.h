// A view's raw data (scene/FrameView.h, docs/views.md) made into a picture.
//
// The tracers write data (ray counts, normals, distances, object numbers); this turns it
// into colours a person can read, so that the data stay comparable between the GLSL
// tracer and the CPU reference and only one place decides how a view looks.
#pragma once

#include "image/Image.h"
#include "scene/FrameView.h"

#include <glm/vec3.hpp>

namespace rt {

// The heatmap frame's totals, the numbers beside its colour legend.
struct HeatmapTotals {
    long long queueRays = 0; // primary, reflected and refracted rays traced
    long long shadowRays = 0;
    int maxRaysPerPixel = 0; // the legend's top: the ramp runs from 0 to this
    long long total() const { return queueRays + shadowRays; }
};

HeatmapTotals heatmapTotals(const Image &heatmapData);

// The heatmap's colour ramp at x in [0, 1]: black, blue, magenta, orange, pale yellow
// (dark is cheap, bright is costly; monotonic in lightness, so it reads in grey too).
glm::vec3 heatRamp(double x);

// Where a pixel of `rays` sits on the ramp of a frame whose costliest pixel has maxRays:
// log(1 + rays) / log(1 + maxRays), so that the many cheap pixels (one primary ray, a
// shadow ray) stay apart from the sky while the few costliest still reach the top.
double heatRampPosition(double rays, int maxRays);

// The picture of a view's data: heatmap, each pixel's rays through heatRampPosition and
// heatRamp; normals 0.5 n + 0.5; depth grey, near bright and far dark, over the
// frame's nearest and farthest hit; object id one distinct colour per object; misses black.
// FrameView::Shaded is returned as it is.
Image colourView(FrameView view, const Image &data);

} // namespace rt
