// Reading a finished frame back from GL: the one readback of the project (the tracer's
// renderImage, bounce_demo's headless frames and window captures).
#pragma once

#include "glcore/GlFunctions.h"

#include "image/Image.h"

#include <vector>

namespace rt {

// The bound read framebuffer's colour, width x height from (0, 0), as RGB top row
// first: GL's rows start at the bottom, and this is the one place they are turned over.
// Alpha is dropped: blending bounce_demo's translucent floor leaves it below 1, and the
// project's images have none. Throws GlError.
Image readColorBuffer(const GlFunctions &gl, int width, int height);

// The bound read framebuffer's GL_COLOR_ATTACHMENT1, an 8-bit unsigned integer target
// (GL_R8UI), width x height from (0, 0), one byte a pixel in GL's row order (bottom row
// first: its readers count, they do not look). Reads colour attachment 0 again after it.
// Throws GlError.
std::vector<unsigned char> readSecondByteBuffer(const GlFunctions &gl, int width, int height);

} // namespace rt
