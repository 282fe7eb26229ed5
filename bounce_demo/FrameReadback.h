// Reading a finished frame back from GL: the one readback both the headless renderer
// and the window's --screenshot / tests use.
#pragma once

#include "FixedFunctionGl.h"

#include "image/Image.h"

namespace rt::bounce {

// The bound read framebuffer's colour, width x height from (0, 0), as RGB top row first
// (GL's rows start at the bottom). Only RGB is read: blending the translucent floor
// leaves alpha below 1, and the project's images have no alpha. Throws GlFunctionError.
Image readColorBuffer(const FixedFunctionGl &gl, int width, int height);

} // namespace rt::bounce
