// The CPU reference tracer: the expected image of every render test.
//
// Written from docs/scene-format.md and docs/tracing-conventions.md alone, in double
// precision, so that it checks the GLSL tracer rather than repeating it. Each pixel is
// traced on its own through the breadth-first ray queue of the design document §5.7.
#pragma once

#include "image/Image.h"
#include "scene/Effects.h"
#include "scene/FrameView.h"
#include "scene/Scene.h"

namespace rt {

struct ReferenceStats {
    long long raysTraced = 0; // queue rays traced (primary, reflected, refracted); not shadow rays
    long long raysDropped = 0; // spawned rays not enqueued: too deep, too weak, or queue full
    // Largest |(|reflected| + |refracted|) - q| / q over all mirror and dielectric hits, q the
    // power p (1 - phong_factor) the hit hands on (before any ray is dropped).
    double maxEnergyError = 0;
};

// Renders scene at width x height, top row first, linear RGB, using `threads` worker threads
// (0: std::thread::hardware_concurrency()). Deterministic: same image whatever the thread count.
Image renderReference(const Scene &scene, int width, int height, int threads = 0, ReferenceStats *stats = nullptr);

// The raw data of a view (scene/FrameView.h, docs/views.md), as glsl.frag writes it under
// its VIEW_* define, with the effects switched off that `effects` says (scene/Effects.h);
// FrameView::Shaded with every effect on is renderReference's image.
Image renderReferenceView(
    const Scene &scene, FrameView view, int width, int height, int threads = 0, const Effects &effects = {});

} // namespace rt
