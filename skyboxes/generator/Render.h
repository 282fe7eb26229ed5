// Turning a colour-per-direction (or per texture coordinate) function into pixels.
#pragma once

#include "image/Image.h"

#include <glm/vec3.hpp>

namespace rt::skygen {

// A sky model: the colour seen along a unit direction, in the values stored in the
// file (the scene format uses skybox values as stored, no sRGB decoding).
using SkyModel = glm::dvec3 (*)(const glm::dvec3 &direction);

// A texture: the colour at (u, v) in [0, 1]^2, u left to right, v bottom to top (the
// tracers' convention: v = 1 is the image's top row).
using TextureModel = glm::dvec3 (*)(double u, double v);

// Each texel is the mean of a 2x2 grid of samples inside it, enough to keep the sun's
// rim, skylines and glyph edges from stair-stepping.
constexpr int samplesPerAxis = 2;

// Face `face` (0..5, +X -X +Y -Y +Z -Z) of a cube map `size` texels a side.
Image renderCubeFace(SkyModel model, int face, int size);

Image renderTexture(TextureModel model, int width, int height);

} // namespace rt::skygen
