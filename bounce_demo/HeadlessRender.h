// Frames without a window: an FBO on a headless context (EGL or OSMesa), read back as
// an rt::Image. What `bounce_demo --render` and the render tests use.
#pragma once

#include "BounceScene.h"
#include "FixedFunctionGl.h"

#include "context/HeadlessContext.h"
#include "image/Image.h"

#include <functional>

namespace rt::bounce {

// Draws with `draw` into a width x height framebuffer object (RGBA8 colour, 24-bit
// depth, 8-bit stencil) on the current context and reads it back, top row first.
// Throws GlError when the FBO is incomplete or a GL call fails.
Image renderOffscreen(const FixedFunctionGl &gl, int width, int height, const std::function<void()> &draw);

struct FrameRequest {
    int width = 640;
    int height = 480;
    double time = 0.0; // simulated seconds since the ball was dropped
    SceneOptions scene;
    Backend backend = Backend::Egl;
};

// The scene's frame at request.time: a compatibility-profile context of the chosen
// backend, the scene advanced in one step (the physics is exact for any step), one
// display(). Throws GlContextError, GlError or ImageError.
Image renderFrame(const FrameRequest &request);

} // namespace rt::bounce
