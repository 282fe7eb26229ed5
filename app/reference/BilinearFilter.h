// Bilinear filtering of an Image, shared by the skybox (clamp) and texture (repeat) lookups.
#pragma once

#include "image/Image.h"

#include <glm/vec3.hpp>

namespace rt::reference {

// What a texel index outside the image reads: GL_CLAMP_TO_EDGE or GL_REPEAT.
enum class TexelWrap { ClampToEdge, Repeat };

// The bilinear mix of the four texels around (x, y), in texel units of an image stored
// top row first: x = 0 is the left edge, y = 0 the top edge, texel (c, r) has its centre
// at (c + 0.5, r + 0.5). The weights are OpenGL's: the fractional part of x - 0.5, y - 0.5.
glm::dvec3 bilinearTexel(const Image &image, double x, double y, TexelWrap wrap);

} // namespace rt::reference
