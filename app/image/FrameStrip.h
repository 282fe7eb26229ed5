// Frames of an animation side by side in one image, for the README's strip of the
// bouncing ball (tools/frame_strip). Pure: images in, image out.
#pragma once

#include "image/Image.h"

#include <stdexcept>
#include <vector>

namespace rt {

// The frames left to right, `gap` pixels of `gapColor` between neighbours. Throws
// std::invalid_argument for no frames, an empty frame, frames of different heights or
// a negative gap.
Image frameStrip(const std::vector<Image> &frames, int gap, const glm::vec3 &gapColor);

} // namespace rt
